// cmerl: the command line. Each command group lives in its own file (pipelines/cli/command.h).
#include <cstdio>
#include <exception>

#include "backends/base/heap_reuse.h"
#include "backends/base/one_line.h"
#include "pipelines/cli/command.h"
#include "pipelines/run/run_output.h"

namespace cmerl::cli {

int Fail(const std::string& message) {
  std::fprintf(stderr, "cmerl: error: %s\n", OneLine(message).c_str());
  return 2;
}

}  // namespace cmerl::cli

int main(int argc, char** argv) {
  using namespace cmerl::cli;
  cmerl::KeepFreedMemoryForReuse();  // before the first large allocation
  CLI::App app{
      "cmerl: model-based RL with kernel conditional mean embeddings, reproducing the thesis's\n"
      "experiments (explorative pseudo-PI, Alg 8) with swappable numerical backends.\n\n"
      "  cmerl list algorithms                      what can be run\n"
      "  cmerl simulate --mdp mountain_car --steps 5 --noise off\n"
      "  cmerl run --config pipelines/experiments/examples/ks_mountain_car.yaml --out out/ks\n"
      "  cmerl optimum --mdp mountain_car           the best return the task allows\n"
      "  cmerl reproduce --profile quick            every figure's runs, then the report\n"};
  app.require_subcommand(0, 1);
  bool version = false;
  app.add_flag("--version", version, "print the version and exit");
  Commands commands;
  AddInspectCommands(app, &commands);
  AddRunCommand(app, &commands);
  AddReproduceCommand(app, &commands);
  AddGoldenCommand(app, argv, &commands);
  AddStudyCommands(app, &commands);
  AddReportCommands(app, &commands);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);
    return Fail(e.what());
  }
  try {
    if (version) {
      std::printf("cmerl %s\n", cmerl::CodeVersion().c_str());
      return 0;
    }
    for (const auto& c : commands)
      if (*c.subcommand) return c.run();
    std::printf("%s", app.help().c_str());
    return 0;
  } catch (const std::exception& e) {
    return Fail(e.what());
  }
}
