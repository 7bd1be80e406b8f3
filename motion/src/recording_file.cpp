#include "csef/motion/recording_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "csef/formats/input_file.hpp"
#include "csef/motion/opensim_storage.hpp"

namespace csef::motion {

Result<Recording> read_recording(const std::string& path, const BvhJointNames& joints) {
  if (Result<void> ok = formats::check_regular_file(path); !ok) return make_error(ok.error());
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".bvh" && ext != ".mot" && ext != ".sto")
    return make_error(path + ": unknown recording format '" + ext +
                      "' (a .bvh, .mot or .sto file)");
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return make_error(path + ": cannot read its size: " + ec.message());
  if (size > kMaxRecordingBytes)
    return make_error(path + ": " + std::to_string(size) + " bytes; a recording is at most " +
                      std::to_string(kMaxRecordingBytes));
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path + ": cannot open");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) return make_error(path + ": cannot read");
  if (text.find('\0') != std::string::npos)
    return make_error(path + ": holds a NUL byte (not a text file)");
  if (ext == ".bvh") return read_bvh(text, path, joints);
  return read_opensim_storage(text, ext.substr(1), path);
}

}  // namespace csef::motion
