#include "output_folder.hpp"

#include "csef/study/path_output.hpp"

namespace csef::study {
namespace {
namespace fs = std::filesystem;
}  // namespace

Result<void> check_output_folder(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    return make_error(dir.string() + ": exists and is not a folder");
  return {};
}

OutputFolder::OutputFolder(const fs::path& dir, bool created) : guard_{dir, created, false} {}

OutputFolder::NewFolderGuard::~NewFolderGuard() {
  std::error_code e;
  if (created && !committed) fs::remove(dir, e);  // only when empty
}

Result<std::unique_ptr<OutputFolder>> OutputFolder::open(const fs::path& dir) {
  std::error_code ec;
  const bool created = !fs::exists(dir, ec);
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) return make_error(dir.string() + ": cannot create the output folder");
  return std::unique_ptr<OutputFolder>(new OutputFolder(dir, created));
}

Result<void> OutputFolder::write(const std::string& name, const std::string& text) {
  return write_text_file(files, file(name), text);
}

Result<void> OutputFolder::stage(std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (Result<std::string> st = files.stage(file(n)); !st) return make_error(st.error());
  return {};
}

Result<void> OutputFolder::commit() {
  if (Result<void> done = files.commit(); !done) return done;
  guard_.committed = true;
  return {};
}

}  // namespace csef::study
