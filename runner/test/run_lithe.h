// Runs the built `lithe` binary and captures what it printed, for command-line tests.
#ifndef LITHE_TESTS_SUPPORT_RUN_LITHE_H_
#define LITHE_TESTS_SUPPORT_RUN_LITHE_H_

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lithe::test {

struct Run {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `args` is appended to the binary's path as shell words (quote them yourself).
inline Run run_lithe(const std::string& args, const std::string& env = "") {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const fs::path out = dir / ("lithe_cli_out_" + tag), err = dir / ("lithe_cli_err_" + tag);
  const std::string cmd = env + " " + std::string(LITHE_BINARY_DIR) + "/bin/lithe " + args + " >" +
                          out.string() + " 2>" + err.string();
  Run r;
  const int status = std::system(cmd.c_str());
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_SUPPORT_RUN_LITHE_H_
