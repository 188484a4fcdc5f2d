// Runs a command line for end-to-end tests, capturing its exit status and both streams.
#pragma once

#include <filesystem>
#include <string>

namespace salto::testing {

struct CommandResult {
  int status = -1;  ///< exit status (128 + signal when killed by one)
  std::string out, err;
};

/// Runs `command` through /bin/sh with standard input from /dev/null.
CommandResult RunCommand(const std::string& command);

/// The salto binary of this build, quoted for the shell.
std::string SaltoBinary();

/// Contents of a file ("" when missing).
std::string ReadFile(const std::string& path);

/// An empty folder of this process's own under the temporary folder, named prefix_<pid>:
/// emptied first, because process ids come round again and a test stopped by a failed
/// assertion leaves its folder behind.
std::filesystem::path FreshTempDir(const std::string& prefix);

}  // namespace salto::testing
