// salto: sediment saltation over a rough bed in a turbulent channel LES.
#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>

#include "app/build_info.hpp"
#include "app/commands.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"
#include "core/stop_request.hpp"
#include "flow/poisson_petsc.hpp"

namespace {

constexpr int kOutputFailed = 4; // a file of the run could not be written

// -o "" would silently mean output/<case name>.
std::string not_empty(const std::string& folder) {
  return folder.empty() ? "the output folder is an empty name" : "";
}

// The command line: one subcommand and what it was given.
struct CommandLine {
  CLI::App app{"salto: channel LES coupled with a Lagrangian saltation model"};
  salto::RunOptions options;
  salto::SweepOptions how;
  bool keys_tsv = false;
  CLI::App* run = nullptr;
  CLI::App* check = nullptr;
  CLI::App* sweep = nullptr;
  CLI::App* keys = nullptr;

  CommandLine() {
    app.require_subcommand(1);
    app.set_version_flag(
        "--version", [] { return salto::version_text(); },
        "print the version, commit, build and library versions, and exit");
    run = app.add_subcommand("run", "run a case file");
    run->add_option("case", options.case_path, "case file (TOML)")->required();
    run->add_option("-o,--output", options.output_dir, "output folder (default output/<case name>)")
        ->check(not_empty);
    run->add_option("--set", options.overrides,
                    "override a case key: dotted.key=value (repeatable)");
    run->add_flag("-q,--quiet", options.quiet, "no progress lines");
    // Anything else that looks like a PETSc option (-ksp_*, -pc_*, ...) goes to PETSc.
    run->allow_extras();
    check = app.add_subcommand("check", "validate a case file and exit");
    check->add_option("case", options.case_path, "case file (TOML)")->required();
    check->add_option("--set", options.overrides, "override a case key: dotted.key=value");
    sweep = app.add_subcommand("sweep", "run every combination of the [sweep] table");
    sweep->add_option("case", options.case_path, "case file (TOML) with a [sweep] table")
        ->required();
    sweep
        ->add_option("-o,--output", options.output_dir,
                     "output folder (default output/<case name>)")
        ->check(not_empty);
    sweep->add_option("--set", options.overrides, "override a case key in every run");
    sweep->add_flag("-q,--quiet", options.quiet, "no progress lines (of a --member run)");
    sweep->add_option("-j,--jobs", how.jobs, "runs at a time")->check(CLI::Range(1, 256));
    auto* list = sweep->add_flag("--list", how.list,
                                 "print the members (index, folder, keys) and exit; nothing runs");
    auto* member = sweep
                       ->add_option("--member", how.member,
                                    "run member I alone into DIR/run_NNN (a job array's task)")
                       ->check(CLI::NonNegativeNumber);
    auto* gather = sweep->add_flag("--gather", how.gather,
                                   "write DIR/results.csv from the members' folders, run "
                                   "elsewhere with --member");
    list->excludes(member)->excludes(gather);
    member->excludes(gather);
    sweep->add_flag("--separate", how.separate,
                    "run every combination as its own process, even a sweep of particle keys "
                    "over a one-way LES (which otherwise runs as one LES with a group each)");
    keys = app.add_subcommand("keys", "list every case-file key as a Markdown table");
    keys->add_flag("--tsv", keys_tsv,
                   "tab-separated, for scripts: key, kind, default, min, max, choices");
  }
};

// The words `salto run` did not take are PETSc options: -name, or -name value
// (a word after an option is its value). False for a stray word.
bool collect_petsc_options(const std::vector<std::string>& extras, bool root) {
  bool after_option = false;
  for (const auto& extra : extras) {
    const bool is_option = extra.size() > 1 && extra[0] == '-';
    if (!is_option && !after_option) {
      if (root) std::fprintf(stderr, "salto: error: unexpected argument '%s'\n", extra.c_str());
      return false;
    }
    salto::command_line_petsc_options() += extra + " ";
    after_option = is_option;
  }
  return true;
}

// Runs the chosen subcommand; its errors become exit codes (2 input, 3 numerical).
int dispatch(const CommandLine& cli, bool root) {
  try {
    if (cli.run->parsed()) return salto::run_case(cli.options);
    if (cli.check->parsed()) return salto::check_case(cli.options);
    if (cli.sweep->parsed()) return salto::sweep_case(cli.options, cli.how);
    if (cli.keys->parsed()) return root ? salto::print_case_keys(cli.keys_tsv) : 0;
  } catch (const salto::InputError& e) {
    if (root) std::fprintf(stderr, "salto: error: %s\n", e.what());
    return 2;
  } catch (const salto::NumericalError& e) {
    if (root) std::fprintf(stderr, "salto: numerical failure: %s\n", e.what());
    return 3;
  } catch (const salto::OutputError& e) {
    // Often one rank's alone (the root writes the text files): the others
    // would wait for it in the next collective, so the job ends here.
    std::fprintf(stderr,
                 "salto: output failed: %s; the last checkpoint written is intact, and no "
                 "temporary file is left of this write\n",
                 e.what());
    // A file whose close failed stays open inside HDF5, which would crash
    // closing it again in MPI_Finalize: the process ends without either.
    std::fflush(stderr);
    MPI_Abort(MPI_COMM_WORLD, kOutputFailed);
    return kOutputFailed;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "salto: error: out of memory (std::bad_alloc): this process could not "
                         "get the memory the scene needs; lower flow.grid.* or particles.count, "
                         "or run on more machines\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "salto: error: %s\n", e.what());
    return 1;
  }
  return 1;
}

} // namespace

int main(int argc, char** argv) {
  salto::MpiSession mpi(&argc, &argv);
  salto::PetscSession petsc;
  // `salto run ... | head` must not kill the run: a closed pipe ends the
  // progress lines (writes fail with EPIPE), not the simulation. Set after
  // PETSc, whose handler pop resets the signals to their defaults.
  std::signal(SIGPIPE, SIG_IGN);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which names
  // the file (exit 4), instead of the signal killing the run without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  salto::install_stop_handlers();
  const bool root = salto::Comm().is_root();
  CommandLine cli;
  try {
    cli.app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = root ? cli.app.exit(e) : 0;
    return rc == 0 ? 0 : 2;
  }
  if (!collect_petsc_options(cli.run->remaining(), root)) return 2;
  return dispatch(cli, root);
}
