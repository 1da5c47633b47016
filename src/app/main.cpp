// salto: sediment saltation over a rough bed in a turbulent channel LES.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "core/stop_request.hpp"
#include "flow/poisson_petsc.hpp"

namespace {
// -o "" would silently mean output/<case name>.
std::string not_empty(const std::string& folder) {
  return folder.empty() ? "the output folder is an empty name" : "";
}
} // namespace

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  int code = 1;
  {
    salto::PetscSession petsc;
    // `salto run ... | head` must not kill the run: a closed pipe ends the
    // progress lines (writes fail with EPIPE), not the simulation. Set after
    // PETSc, whose handler pop resets the signals to their defaults.
    std::signal(SIGPIPE, SIG_IGN);
    salto::install_stop_handlers();
    const bool root = salto::Comm().is_root();
    CLI::App app{"salto: channel LES coupled with a Lagrangian saltation model"};
    app.require_subcommand(1);
    salto::RunOptions opts;
    auto* run = app.add_subcommand("run", "run a case file");
    run->add_option("case", opts.case_path, "case file (TOML)")->required();
    run->add_option("-o,--output", opts.output_dir, "output folder (default output/<case name>)")
        ->check(not_empty);
    run->add_option("--set", opts.overrides, "override a case key: dotted.key=value (repeatable)");
    run->add_flag("-q,--quiet", opts.quiet, "no progress lines");
    // Anything else that looks like a PETSc option (-ksp_*, -pc_*, ...) goes to PETSc.
    run->allow_extras();
    auto* check = app.add_subcommand("check", "validate a case file and exit");
    check->add_option("case", opts.case_path, "case file (TOML)")->required();
    check->add_option("--set", opts.overrides, "override a case key: dotted.key=value");
    int jobs = 1;
    auto* sweep = app.add_subcommand("sweep", "run every combination of the [sweep] table");
    sweep->add_option("case", opts.case_path, "case file (TOML) with a [sweep] table")->required();
    sweep->add_option("-o,--output", opts.output_dir, "output folder (default output/<case name>)")
        ->check(not_empty);
    sweep->add_option("--set", opts.overrides, "override a case key in every run");
    sweep->add_option("-j,--jobs", jobs, "runs at a time")->check(CLI::Range(1, 256));
    bool separate = false;
    sweep->add_flag("--separate", separate,
                    "run every combination as its own process, even a sweep of particle keys "
                    "over a one-way LES (which otherwise runs as one LES with a group each)");
    auto* keys = app.add_subcommand("keys", "list every case-file key as a Markdown table");
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = root ? app.exit(e) : 0;
      return rc == 0 ? 0 : 2;
    }
    // PETSc options: -name, or -name value (a word after an option is its value).
    bool after_option = false;
    for (const auto& extra : run->remaining()) {
      const bool is_option = extra.size() > 1 && extra[0] == '-';
      if (!is_option && !after_option) {
        if (root) std::fprintf(stderr, "salto: error: unexpected argument '%s'\n", extra.c_str());
        return 2;
      }
      salto::command_line_petsc_options() += extra + " ";
      after_option = is_option;
    }
    try {
      if (run->parsed()) code = salto::run_case(opts);
      if (check->parsed()) code = salto::check_case(opts);
      if (sweep->parsed()) code = salto::sweep_case(opts, jobs, separate);
      if (keys->parsed()) code = root ? salto::print_case_keys() : 0;
    } catch (const salto::InputError& e) {
      if (root) std::fprintf(stderr, "salto: error: %s\n", e.what());
      code = 2;
    } catch (const salto::NumericalError& e) {
      if (root) std::fprintf(stderr, "salto: numerical failure: %s\n", e.what());
      code = 3;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "salto: error: %s\n", e.what());
      code = 1;
    }
  }
  return code;
}
