// write_field replaces files atomically: on failure the target is untouched and no
// temporary file is left behind.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include <catch2/catch.hpp>

#include "csef/formats/hdf5_io.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;
namespace fs = std::filesystem;

TEST_CASE("write_field into a missing directory fails and creates nothing", "[formats][atomic]") {
  TempDir dir;
  const std::string path = dir.file("no_such_dir/field.h5");
  const auto r = write_field(path, test::small_field());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == path + ": directory '" + dir.file("no_such_dir") + "' does not exist");
  CHECK(dir.entries().empty());
}

TEST_CASE("write_field onto a directory fails and leaves it alone", "[formats][atomic]") {
  TempDir dir;
  fs::create_directory(dir.path() / "field.h5");
  const std::string path = dir.file("field.h5");
  const auto r = write_field(path, test::small_field());
  REQUIRE_FALSE(r.ok());
  CHECK(r.error() == path + ": is a directory");
  CHECK(dir.entries() == std::vector<std::string>{"field.h5"});
  CHECK(fs::is_directory(path));
}

TEST_CASE("overwriting a file replaces it and leaves no temporary", "[formats][atomic]") {
  TempDir dir;
  const std::string path = dir.file("field.h5");
  REQUIRE(write_field(path, test::small_field()).ok());
  const FieldFile second = test::make_field({3, 3, 3});
  REQUIRE(write_field(path, second).ok());
  auto r = read_field(path);
  REQUIRE(r.ok());
  test::require_identical(second, r.value());
  CHECK(dir.entries() == std::vector<std::string>{"field.h5"});
}

TEST_CASE("a write that fails midway leaves the old file loadable and no temporary",
          "[formats][atomic]") {
  TempDir dir;
  const std::string path = dir.file("field.h5");
  const FieldFile old_field = test::small_field();
  REQUIRE(write_field(path, old_field).ok());

  // A real I/O failure in the middle of the write: a child process whose file size limit
  // (RLIMIT_FSIZE) is far below the size of the new file, so HDF5's write() calls fail with
  // EFBIG after the temporary has been created and partly written.
  int pipe_fd[2];
  REQUIRE(::pipe(pipe_fd) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(pipe_fd[0]);
    ::signal(SIGXFSZ, SIG_IGN);  // get EFBIG instead of being killed
    const rlimit limit{64 * 1024, 64 * 1024};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    FieldFile big = test::make_field({120, 100, 50}, true, 0);  // ~10 MB of float32
    const auto r = write_field(path, big, WriteOptions{0});
    const std::string msg = r.ok() ? std::string("unexpected success") : r.error();
    [[maybe_unused]] const auto n = ::write(pipe_fd[1], msg.data(), msg.size());
    ::close(pipe_fd[1]);
    ::_exit(r.ok() ? 1 : 0);
  }
  ::close(pipe_fd[1]);
  std::string msg;
  char buf[512];
  for (ssize_t n; (n = ::read(pipe_fd[0], buf, sizeof buf)) > 0;) msg.append(buf, n);
  ::close(pipe_fd[0]);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  INFO("child said: " << msg);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
  CHECK(msg.rfind(path + ": ", 0) == 0);
  CHECK(msg.find('\n') == std::string::npos);
  CHECK(msg.find("File too large") != std::string::npos);  // the system's reason, kept short

  auto r = read_field(path);
  INFO(r.error());
  REQUIRE(r.ok());
  test::require_identical(old_field, r.value());
  CHECK(dir.entries() == std::vector<std::string>{"field.h5"});
}
