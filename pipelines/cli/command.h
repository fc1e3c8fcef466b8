#pragma once
// The command line's parts: each command group (one file in pipelines/cli/) adds its
// subcommands to the app, each with what it runs once parsed. Exceptions stop in main: a user
// gets one line naming the problem and a non-zero exit, never a partial results file.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace cmerl::cli {

struct Command {
  CLI::App* subcommand;      // parsed when the user named it
  std::function<int()> run;  // its exit status
};
using Commands = std::vector<Command>;

// One line on stderr, "cmerl: error: …", and exit status 2.
int Fail(const std::string& message);

// In the order `cmerl --help` lists them.
void AddInspectCommands(CLI::App& app, Commands* commands);    // list, simulate, optimum
void AddRunCommand(CLI::App& app, Commands* commands);         // run
void AddReproduceCommand(CLI::App& app, Commands* commands);   // reproduce
// golden: re-executes itself single-threaded with OpenBLAS's kernels named (argv for that).
void AddGoldenCommand(CLI::App& app, char** argv, Commands* commands);
void AddStudyCommands(CLI::App& app, Commands* commands);      // regression, group-norms,
                                                               // sparsify-basis, value-error
void AddReportCommands(CLI::App& app, Commands* commands);     // report, claims

}  // namespace cmerl::cli
