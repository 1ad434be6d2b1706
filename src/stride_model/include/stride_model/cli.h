#pragma once

// Shared by the command-line tools of stride_model and llama_experiments.

#include <CLI/CLI.hpp>

#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace stride_model {
namespace cli {

/// One-line error on stderr, exit code 1.
inline int fail(const std::string& tool, const std::string& message) {
  std::cerr << tool << ": error: " << message << std::endl;
  return 1;
}

/// Parses the command line; on a usage error prints one line (or the help) and returns the exit code.
/// Returns -1 when parsing succeeded and the tool should go on.
inline int parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << " (see --help)" << std::endl;
    return e.get_exit_code() == 0 ? 1 : e.get_exit_code();
  }
  return -1;
}

inline void printJson(const nlohmann::json& j) { std::cout << j.dump(2) << std::endl; }

}  // namespace cli
}  // namespace stride_model
