// A checkpoint's run record: what it keeps of the run, and the keys a
// continued run may change and may not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/run_checkpoint.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

using namespace salto;
namespace fs = std::filesystem;

namespace {

PreparedRun scene_run(const std::string& text, const fs::path& output) {
  RunOptions options;
  options.output_dir = output.string();
  return prepare_scene(CaseFile::from_string(text, "test.toml"), options);
}

const char* kScene = "[flow]\nmode = \"loglaw\"\n[particles]\ncount = 10\nend_time = 5.0\n";

fs::path record_path(const std::string& tag) {
  return fs::temp_directory_path() /
         ("salto_run_record_" + tag + "_np" + std::to_string(Comm().size()) + ".h5");
}

} // namespace

TEST(RunRecord, OnlyKeysThatComputeNothingMayChange) {
  for (const char* key :
       {"run.end_time", "run.checkpoint_interval", "run.progress_interval_s", "run.restart"})
    EXPECT_TRUE(may_change_on_restart(key)) << key;
  for (const char* key : {"flow.re_tau", "particles.dt", "run.seed", "flow.sgs.model"})
    EXPECT_FALSE(may_change_on_restart(key)) << key;
}

TEST(RunRecord, RoundTripsAndRefusesAChangedKeyByName) {
  const fs::path path = record_path("round_trip");
  const PreparedRun run = scene_run(kScene, fs::temp_directory_path() / "salto_rr_out");
  {
    H5File file(path.string(), H5File::Mode::Create, Comm().get());
    write_run_record(file, run, RunRecord{Comm().size(), 1234, 7, {2.0, 3.0}});
  }
  const RunRecord back = read_run_record(path.string(), run);
  EXPECT_EQ(back.ranks, Comm().size());
  EXPECT_EQ(back.history_bytes, 1234);
  EXPECT_EQ(back.snapshots, 7);
  EXPECT_EQ(back.loop, (std::vector<double>{2.0, 3.0}));
  // A later end time continues the run; another step does not.
  EXPECT_NO_THROW(
      read_run_record(path.string(), scene_run(std::string(kScene) + "[run]\nend_time = 9.0\n",
                                               fs::temp_directory_path())));
  try {
    read_run_record(path.string(),
                    scene_run("[flow]\nmode = \"loglaw\"\n[particles]\ncount = 10\nend_time = "
                              "5.0\ndt = 0.01\n",
                              fs::temp_directory_path()));
    ADD_FAILURE() << "a changed particles.dt was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particles.dt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flow.init.type"), std::string::npos) << e.what();
  }
  Comm().barrier();
  if (Comm().is_root()) fs::remove(path);
}

TEST(RunRecord, AFileWithoutOneIsRefused) {
  const fs::path path = record_path("empty");
  {
    H5File file(path.string(), H5File::Mode::Create, Comm().get());
    file.write_array("time", {1.0});
  }
  EXPECT_THROW(read_run_record(path.string(), scene_run(kScene, fs::temp_directory_path())),
               InputError);
  Comm().barrier();
  if (Comm().is_root()) fs::remove(path);
}
