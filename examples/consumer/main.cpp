// Simulates the dive file given as the argument and prints the results JSON (the document of
// `salto simulate FILE --json OUT`) on standard output.
#include <exception>
#include <iostream>

#include "salto/io/dive_file.hpp"
#include "salto/io/results.hpp"
#include "salto/simulate.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: salto_consumer DIVE_FILE\n";
    return 2;
  }
  try {
    const salto::Dive dive = salto::io::LoadDiveFile(argv[1]);
    const salto::SimulateOptions options;  // the library's defaults, as `salto simulate`
    const salto::SimulationResult result = salto::Simulate(dive, options);
    std::cout << salto::io::ResultJson(dive, result, options);
  } catch (const std::exception& e) {
    std::cerr << "salto_consumer: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
