// Writes the test avatars (test_files.cpp) as files, for the CLI tests of `mesen avatar-info`:
// write_test_avatars DIR → DIR/test_vrm1.vrm, DIR/test_vrm0.vrm, DIR/test_plain.glb.
#include <cstdio>
#include <fstream>
#include <string>

#include "test_files.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_test_avatars DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const auto write = [&](const std::string& name, const std::vector<std::uint8_t>& bytes) {
    std::ofstream(dir + "/" + name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  };
  write("test_vrm1.vrm", mesen::avatar::test::vrm1_glb());
  write("test_vrm0.vrm", mesen::avatar::test::vrm0_glb());
  write("test_plain.glb", mesen::avatar::test::plain_glb());
  return 0;
}
