// Other tools must see what the schema promises: h5py reads the dimension scales and the
// string attributes as str.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "csef/formats/hdf5_io.hpp"
#include "test_support.hpp"

using namespace csef::formats;
using csef::formats::test::TempDir;

namespace {

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0; }

// Runs a python snippet with the file path as argv[1]; returns stdout (and the exit code).
std::string run_python(const std::string& code, const std::string& file, int& rc) {
  const std::string script = file + ".py";
  test::write_text_file(script, code);
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + file + "' 2>&1";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
    rc = ::pclose(p);
  } else {
    rc = -1;
  }
  std::remove(script.c_str());
  return out;
}

}  // namespace

TEST_CASE("h5py sees the dimension scales and str attributes", "[formats][interop]") {
  if (!have_h5py()) {
    WARN("/usr/bin/python3 has no h5py; skipping the interoperability check");
    return;
  }
  TempDir dir;
  const std::string path = dir.file("field.h5");
  FieldFile f = test::make_field({5, 4, 3});
  f.attributes.push_back({"regions", std::vector<std::string>{"shoulder", "elbow"}});
  REQUIRE(write_field(path, f).ok());

  const std::string code = R"(import sys, h5py
f = h5py.File(sys.argv[1], 'r')
v = f['value']
print('value dims', [v.dims[i][0].name for i in range(3)])
print('value labels', [v.dims[i].label for i in range(3)])
g = f['gradient']
print('gradient dims', [g.dims[i][0].name for i in range(4)])
print('q0 is scale', h5py.h5ds.is_scale(f['q0'].id), f['q0'].dtype, f['value'].dtype)
print('kind', type(f.attrs['kind']).__name__, f.attrs['kind'])
print('schema', f.attrs['csef_schema'], int(f.attrs['csef_schema_version']))
print('regions', [type(s).__name__ for s in f.attrs['regions']], list(f.attrs['regions']))
print('units', f['q0'].attrs['units'], f['value'].attrs['long_name'])
print('chunks', v.chunks is not None, v.compression, v.shuffle)
def fnv1a64(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xffffffffffffffff
    return 'fnv1a64:%016x' % h
print('checksum', fnv1a64(g[...].astype('<f4').tobytes()) == g.attrs['checksum'])
)";
  int rc = 0;
  const std::string out = run_python(code, path, rc);
  INFO(out);
  REQUIRE(rc == 0);
  CHECK(out.find("value dims ['/q0', '/q1', '/q2']") != std::string::npos);
  CHECK(out.find("gradient dims ['/q0', '/q1', '/q2', '/component']") != std::string::npos);
  CHECK(out.find("q0 is scale True float64 float32") != std::string::npos);
  CHECK(out.find("kind str csef") != std::string::npos);
  CHECK(out.find("schema csef-field 1") != std::string::npos);
  CHECK(out.find("regions ['str', 'str'] ['shoulder', 'elbow']") != std::string::npos);
  CHECK(out.find("units rad ergonomic cost") != std::string::npos);
  CHECK(out.find("chunks True gzip True") != std::string::npos);
  CHECK(out.find("checksum True") != std::string::npos);  // the documented definition
}
