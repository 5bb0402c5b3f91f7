// `shakebox run CONFIG`: one run of the shaken tray into a run directory.
#include "command.hpp"
#include "shakebox/io/config.hpp"
#include "shakebox/scenario/tray_run.hpp"

namespace {

struct RunArgs {
  std::string config;
  std::string out = "out/run";
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  bool vtk = false;
};

const bool registered = shakebox::app::register_command([](CLI::App& root) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = root.add_subcommand("run", "Simulate the shaken tray described by CONFIG (TOML)");
  cmd->add_option("config", args->config, "Config file (see docs/config.md)")->required();
  cmd->add_option("--out", args->out, "Run directory")->capture_default_str();
  cmd->add_option("--set", args->overrides, "Override a key: section.key=value (repeatable)");
  cmd->add_option("--threads", args->threads, "Threads (0: run.threads, else all cores)");
  cmd->add_flag("--quiet", args->quiet, "No progress or log lines on stderr");
  cmd->add_flag("--vtk", args->vtk, "Also write VTK snapshots for ParaView (output.vtk)");
  cmd->callback([args] {
    auto overrides = args->overrides;
    if (args->vtk) overrides.push_back("output.vtk=true");
    const auto config = shakebox::io::load_config(args->config, overrides);
    shakebox::scenario::RunOptions options;
    options.out_dir = args->out;
    options.threads = args->threads;
    options.quiet = args->quiet;
    const auto result = shakebox::scenario::run_tray(config, options);
    if (!result.ok) throw shakebox::app::ExitCode{shakebox::app::kExitFailure};
  });
});

}  // namespace
