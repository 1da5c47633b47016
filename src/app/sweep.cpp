// `salto sweep`: expands the scene's [sweep] table (every combination of the
// listed values) into runs of this same executable, N at a time, each in its
// own sub-folder, and gathers their key results into DIR/results.csv.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/output_folder.hpp"
#include "app/run_support.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/folder_lock.hpp"
#include "core/mpi_comm.hpp"

extern char** environ;

namespace salto {

namespace fs = std::filesystem;

namespace {

// Numbers as short as they are exact enough to read back (1.87, not 1.8700000000000001).
std::string short_text(const toml::value& v) {
  char buf[64];
  if (v.is_floating()) {
    std::snprintf(buf, sizeof buf, "%.10g", v.as_floating());
    return buf;
  }
  if (v.is_string()) return v.as_string().str;
  return toml::format(v);
}

// A CSV field: quoted (RFC 4180) when it holds a comma, a quote or a line break,
// as a swept list such as particles.forces does.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// Each swept key with its values as TOML text.
using SweepEntries = std::vector<std::pair<std::string, std::vector<std::string>>>;

// A member's folder name in DIR: run_000, run_001, ...
std::string member_name(std::size_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%03zu", i);
  return name;
}

struct SweepRun {
  std::vector<std::string> values; // one per swept key
  fs::path folder;
  pid_t pid = -1;
  int status = -1;
};

// The environment without Open MPI's launch variables, so each child starts
// as a fresh singleton MPI process.
std::vector<std::string> child_environment() {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e) {
    const std::string v(*e);
    if (v.rfind("OMPI_", 0) == 0 || v.rfind("PMIX_", 0) == 0) {
      if (v.rfind("OMPI_ALLOW_RUN_AS_ROOT", 0) != 0) continue;
    }
    env.push_back(v);
  }
  return env;
}

pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env,
            const fs::path& log) {
  std::vector<char*> argv, envp;
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  for (const auto& e : env)
    envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error(std::string("cannot start a sweep run: ") + strerror(rc));
  return pid;
}

} // namespace

std::vector<std::vector<std::string>> sweep_combinations(const RunOptions& options,
                                                         const CaseFile& scene) {
  const auto entries = scene.sweep_entries();
  // Every combination, the last key varying fastest.
  std::vector<std::vector<std::string>> runs(1);
  for (const auto& [key, values] : entries) {
    std::vector<std::vector<std::string>> next;
    for (const auto& r : runs)
      for (const auto& v : values) {
        next.push_back(r);
        next.back().push_back(v);
      }
    runs = next;
  }
  if (entries.empty()) return {};
  // Check every combination before anything runs or is written.
  for (const auto& r : runs) {
    RunOptions o = options;
    for (std::size_t k = 0; k < entries.size(); ++k)
      o.overrides.push_back(entries[k].first + "=" + r[k]);
    try {
      (void)prepare(o);
    } catch (const InputError& e) {
      std::string which;
      for (std::size_t k = 0; k < entries.size(); ++k)
        which += (k ? ", " : "") + entries[k].first + " = " + r[k];
      throw InputError(std::string(e.what()) + " (in the sweep's combination " + which + ")");
    }
  }
  return runs;
}

namespace {

// Removes the run_NNN folders of DIR numbered `from` and up.
void remove_run_folders(const fs::path& output, std::size_t from) {
  for (const auto& entry : fs::directory_iterator(output)) {
    unsigned index = 0;
    if (entry.is_directory() &&
        std::sscanf(entry.path().filename().string().c_str(), "run_%u", &index) == 1 &&
        index >= from)
      fs::remove_all(entry.path());
  }
}

// DIR/results.csv: a row per combination, its key results from the
// results.toml in its folder.
void write_results_csv(const fs::path& output, const SweepEntries& entries,
                       const std::vector<SweepRun>& runs) {
  AtomicFile csv_file(output / "results.csv");
  std::ofstream& csv = csv_file.stream();
  for (const auto& [key, values] : entries)
    csv << key << ',';
  csv << "folder";
  for (const char* c : kResultColumns)
    csv << ',' << c;
  csv << ",exit_code\n";
  for (const auto& r : runs) {
    for (const auto& v : r.values) {
      std::istringstream in("v = " + v);
      csv << csv_field(short_text(toml::find(toml::parse(in, "sweep"), "v"))) << ',';
    }
    csv << fs::relative(r.folder, output).string();
    std::map<std::string, std::string> results;
    const fs::path res = r.folder / "results.toml";
    if (r.status == 0 && fs::exists(res)) {
      const toml::value t = toml::parse(res.string());
      for (const char* c : kResultColumns)
        if (t.contains(c)) results[c] = short_text(t.at(c));
    }
    for (const char* c : kResultColumns)
      csv << ',' << (results.count(c) ? results[c] : "");
    csv << ',' << r.status << '\n';
  }
  csv_file.commit();
}

// A sweep of particle keys only over a one-way live LES needs one LES: the
// combinations become grain groups of one run (groups/run_NNN).
bool sweeps_groups(const PreparedRun& base, const SweepEntries& entries) {
  if (base.settings.flow_mode != FlowMode::Les || base.scene.has_groups()) return false;
  if (base.scene.boolean("particles.two_way")) return false;
  for (const auto& [key, values] : entries)
    if (key.rfind("particles.", 0) != 0 || key == "particles.two_way" || key == "particles.group")
      return false;
  return true;
}

int sweep_as_groups(const RunOptions& options, const PreparedRun& base, const SweepEntries& entries,
                    std::vector<SweepRun>& runs) {
  const Comm world;
  CaseFile scene = base.scene;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<std::pair<std::string, std::string>> keys;
    for (std::size_t k = 0; k < entries.size(); ++k)
      keys.emplace_back(entries[k].first.substr(std::string("particles.").size()),
                        runs[i].values[k]);
    const std::string name = member_name(i);
    scene.add_group(name, keys);
    runs[i].folder = base.output / "groups" / name;
  }
  RunOptions o = options;
  o.output_dir = base.output.string();
  const PreparedRun run = prepare_scene(scene, o);
  if (world.is_root())
    std::fprintf(stderr,
                 "salto sweep: %zu combinations of particle keys over one one-way LES: one run "
                 "with a grain group each (%s/groups/run_NNN) on %d rank(s)\n",
                 runs.size(), base.output.string().c_str(), world.size());
  // The LES run holds this folder again (its own lock, the same process).
  const OutputFolder folder(base.output, {}, "salto sweep " + shell_quoted(options.case_path));
  // Folders of an earlier sweep run as separate processes would read as this one's.
  if (world.is_root()) remove_run_folders(base.output, 0);
  const int rc = run_flow_case(run, o);
  for (auto& r : runs)
    r.status = rc;
  if (world.is_root()) {
    write_results_csv(base.output, entries, runs);
    std::fprintf(stderr, "salto sweep: results in %s\n", (base.output / "results.csv").c_str());
  }
  return rc;
}

// DIR/run_NNN/exit_code: how a member ended, for --gather.
void write_exit_code(const fs::path& folder, int code) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  AtomicFile file(folder / "exit_code");
  file.stream() << code << "\n";
  file.commit();
}

int read_exit_code(const fs::path& folder) {
  std::ifstream in(folder / "exit_code");
  int code = -1;
  return (in >> code) ? code : -1; // -1: the member has not ended (or never ran)
}

// The members, one a line: index, folder, the swept keys (stdout, root).
int list_members(const SweepEntries& entries, const std::vector<SweepRun>& runs) {
  if (!Comm().is_root()) return 0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::printf("%zu\t%s", i, runs[i].folder.filename().c_str());
    for (std::size_t k = 0; k < entries.size(); ++k)
      std::printf("\t%s", shell_quoted(entries[k].first + "=" + runs[i].values[k]).c_str());
    std::printf("\n");
  }
  return 0;
}

// One member as `salto run` would run it, its exit code kept in its folder
// (but when the folder is another run's: that run keeps its own).
int run_member(const RunOptions& options, const SweepEntries& entries,
               const std::vector<SweepRun>& runs, long long index) {
  if (index >= static_cast<long long>(runs.size()))
    throw InputError("--member " + std::to_string(index) + ": the sweep has " +
                     std::to_string(runs.size()) + " members (0 to " +
                     std::to_string(runs.size() - 1) + "; --list prints them)");
  const SweepRun& r = runs[static_cast<std::size_t>(index)];
  RunOptions o = options;
  o.output_dir = r.folder.string();
  for (std::size_t k = 0; k < entries.size(); ++k)
    o.overrides.push_back(entries[k].first + "=" + r.values[k]);
  const bool root = Comm().is_root();
  try {
    const int code = run_case(o);
    if (root) write_exit_code(r.folder, code);
    return code;
  } catch (const FolderInUse&) {
    throw;
  } catch (const InputError&) {
    if (root) write_exit_code(r.folder, 2);
    throw;
  } catch (const NumericalError&) {
    if (root) write_exit_code(r.folder, 3);
    throw;
  }
}

// DIR/results.csv from the members' folders, as the sweep run here writes it.
int gather_members(const fs::path& output, const SweepEntries& entries,
                   std::vector<SweepRun>& runs) {
  if (!Comm().is_root()) return 0;
  if (!fs::is_directory(output))
    throw InputError("--gather: '" + output.string() + "' is not a folder of the sweep's members");
  const FolderLock lock(output, "salto sweep --gather");
  int missing = 0;
  for (auto& r : runs)
    if ((r.status = read_exit_code(r.folder)) < 0) ++missing;
  write_results_csv(output, entries, runs);
  std::fprintf(stderr, "salto sweep: results of %zu members in %s", runs.size(),
               (output / "results.csv").c_str());
  if (missing > 0) std::fprintf(stderr, " (%d not ended: exit_code -1)", missing);
  std::fprintf(stderr, "\n");
  return missing == 0 ? 0 : 1;
}

// The combinations run here as processes, `jobs` at a time.
int sweep_here(const RunOptions& options, const PreparedRun& base, const SweepEntries& entries,
               std::vector<SweepRun>& runs, int jobs) {
  if (Comm().size() > 1)
    throw InputError("salto sweep runs these cases as separate processes (only a sweep of "
                     "particle keys over a one-way LES runs as one): start it without mpirun");
  const OutputFolder folder(base.output, {}, "salto sweep " + shell_quoted(options.case_path));
  // Folders of a larger earlier sweep here would read as this sweep's runs.
  remove_run_folders(base.output, runs.size());
  const std::vector<std::string> env = child_environment();
  std::size_t next = 0, running = 0, done = 0;
  int failures = 0;
  std::fprintf(stderr, "salto sweep: %zu runs, %d at a time, in %s\n", runs.size(), jobs,
               base.output.string().c_str());
  while (done < runs.size()) {
    while (running < static_cast<std::size_t>(jobs) && next < runs.size()) {
      SweepRun& r = runs[next];
      std::vector<std::string> args = {"salto",           "run", options.case_path, "-o",
                                       r.folder.string(), "-q"};
      for (const auto& o : options.overrides)
        args.insert(args.end(), {"--set", o});
      for (std::size_t k = 0; k < entries.size(); ++k)
        args.insert(args.end(), {"--set", entries[k].first + "=" + r.values[k]});
      fs::create_directories(r.folder);
      fs::remove(r.folder / "exit_code");
      r.pid = spawn(args, env, r.folder / "stderr.log");
      ++running;
      ++next;
    }
    int status = 0;
    const pid_t pid = wait(&status);
    if (pid < 0) break;
    for (auto& r : runs)
      if (r.pid == pid) {
        r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
        write_exit_code(r.folder, r.status);
        --running;
        ++done;
        if (r.status != 0) ++failures;
        std::fprintf(stderr, "salto sweep: %zu/%zu done (%s: exit %d)\n", done, runs.size(),
                     r.folder.filename().c_str(), r.status);
      }
  }
  write_results_csv(base.output, entries, runs);
  std::fprintf(stderr, "salto sweep: results in %s\n", (base.output / "results.csv").c_str());
  return failures == 0 ? 0 : 1;
}

} // namespace

int sweep_case(const RunOptions& options, const SweepOptions& how) {
  const PreparedRun base = prepare(options);
  const SweepEntries entries = base.scene.sweep_entries();
  if (entries.empty()) throw InputError(options.case_path + ": no [sweep] table to expand");
  std::vector<SweepRun> runs;
  for (auto& values : sweep_combinations(options, base.scene))
    runs.push_back(SweepRun{std::move(values), base.output / member_name(runs.size()), -1, -1});
  if (how.list) return list_members(entries, runs);
  if (how.member >= 0) return run_member(options, entries, runs, how.member);
  if (how.gather) return gather_members(base.output, entries, runs);
  if (!how.separate && sweeps_groups(base, entries))
    return sweep_as_groups(options, base, entries, runs);
  return sweep_here(options, base, entries, runs, how.jobs);
}

} // namespace salto
