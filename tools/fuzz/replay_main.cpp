// A main for the fuzz targets where libFuzzer is not linked (a GCC build): runs the target once on each file
// named on the command line, so that the inputs that once failed (tools/fuzz/regressions) are tests of the
// normal build. A finding aborts, as under libFuzzer; a file that cannot be read exits 2.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::cerr << argv[i] << ": cannot read the file\n";
      return 2;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::cout << (argc - 1) << " inputs ran\n";
  return 0;
}
