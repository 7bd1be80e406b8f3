#include "csef/study/figure_script.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <sys/wait.h>

namespace csef::study {

namespace {
namespace fs = std::filesystem;

// Single-quoted for the shell: ' becomes '\''.
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string python() {
  if (const char* p = std::getenv("CSEF_PYTHON"); p && *p) return p;
  std::error_code ec;
  // Debian's interpreter has Debian's matplotlib; a python3 earlier on PATH (a virtualenv,
  // pyenv) may not.
  if (fs::exists("/usr/bin/python3", ec)) return "/usr/bin/python3";
  return "python3";
}
}  // namespace

Result<std::string> find_shipped(const std::string& folder, const std::string& name) {
  std::vector<fs::path> dirs;
  std::string env = "CSEF_" + folder + "_DIR";
  for (char& c : env) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (const char* d = std::getenv(env.c_str()); d && *d) dirs.emplace_back(d);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back(exe.parent_path().parent_path() / "share" / "csef" / folder);
#ifdef CSEF_SOURCE_TREE
  dirs.push_back(fs::path(CSEF_SOURCE_TREE) / folder);
#endif
  for (const fs::path& d : dirs)
    if (fs::is_regular_file(d / name, ec)) return (d / name).string();
  return make_error(folder + "/" + name + " not found (set " + env +
                    " to the folder that holds it)");
}

Result<std::string> find_tool(const std::string& name) { return find_shipped("tools", name); }

Result<void> run_figure_script(const std::string& name, const std::vector<std::string>& args) {
  Result<std::string> script = find_tool(name);
  if (!script) return make_error(script.error());
  std::string cmd = quote(python()) + " " + quote(script.value());
  for (const std::string& a : args) cmd += " " + quote(a);
  cmd += " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return make_error("cannot start python3 for tools/" + name);
  std::string output;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  const int status = pclose(p);
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) return {};
  if (code == 127) return make_error("python3 not found: install python3 and python3-matplotlib");
  // The script's last line says why (e.g. "matplotlib is not installed").
  std::string last;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);)
    if (!line.empty()) last = line;
  return make_error("tools/" + name +
                    " failed: " + (last.empty() ? "exit " + std::to_string(code) : last));
}

}  // namespace csef::study
