// Loading a dive or a body for a command, with what loading noticed on standard error.
#include <iostream>

#include "command.hpp"
#include "salto/io/dive_file.hpp"

namespace salto::cli {
namespace {

void PrintNotes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::cerr << "salto: note: " << n << "\n";
}

}  // namespace

Dive LoadDive(const std::string& file) {
  std::vector<std::string> notes;
  Dive dive = io::LoadDiveFile(file, &notes);
  PrintNotes(notes);
  return dive;
}

Dive LoadBody(const std::string& file) {
  std::vector<std::string> notes;
  Dive dive = io::LoadBodyFile(file, &notes);
  PrintNotes(notes);
  return dive;
}

}  // namespace salto::cli
