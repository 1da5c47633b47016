// salto: sediment saltation over a rough bed in a turbulent channel LES.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "flow/poisson_petsc.hpp"

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  int code = 1;
  {
    salto::PetscSession petsc;
    const bool root = salto::Comm().is_root();
    CLI::App app{"salto: channel LES coupled with a Lagrangian saltation model"};
    app.require_subcommand(1);
    salto::RunOptions opts;
    auto* run = app.add_subcommand("run", "run a case file");
    run->add_option("case", opts.case_path, "case file (TOML)")->required();
    run->add_option("-o,--output", opts.output_dir, "output folder (default output/<case name>)");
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
    sweep->add_option("-o,--output", opts.output_dir, "output folder (default output/<case name>)");
    sweep->add_option("--set", opts.overrides, "override a case key in every run");
    sweep->add_option("-j,--jobs", jobs, "runs at a time")->check(CLI::PositiveNumber);
    auto* keys = app.add_subcommand("keys", "list every case-file key as a Markdown table");
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = root ? app.exit(e) : 0;
      return rc == 0 ? 0 : 2;
    }
    for (const auto& extra : run->remaining()) {
      if (extra.empty() || extra[0] != '-') {
        if (root) std::fprintf(stderr, "salto: error: unexpected argument '%s'\n", extra.c_str());
        return 2;
      }
      salto::command_line_petsc_options() += extra + " ";
    }
    try {
      if (run->parsed()) code = salto::run_case(opts);
      if (check->parsed()) code = salto::check_case(opts);
      if (sweep->parsed()) code = salto::sweep_case(opts, jobs);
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
