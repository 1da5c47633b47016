// What every run shares: the flow mode's names, the scene's groups, and an
// output folder opened without the stale files of an earlier run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/output_folder.hpp"
#include "app/run_support.hpp"
#include "core/errors.hpp"
#include "core/mpi_comm.hpp"

using namespace salto;
namespace fs = std::filesystem;

TEST(RunSupport, FlowModesReadAsTheyAreWritten) {
  for (FlowMode m : {FlowMode::Les, FlowMode::Replay, FlowMode::LogLaw, FlowMode::Quiescent})
    EXPECT_EQ(flow_mode_from_text(flow_mode_name(m)), m);
  EXPECT_TRUE(in_channel(FlowMode::Les));
  EXPECT_TRUE(in_channel(FlowMode::Replay));
  EXPECT_FALSE(in_channel(FlowMode::LogLaw));
}

TEST(RunSupport, GroupsCarryTheirGrainsAndFolders) {
  RunOptions options;
  options.output_dir = "out";
  const PreparedRun run = prepare_scene(
      CaseFile::from_string("[flow]\nre_tau = 180.0\n[flow.grid]\nnx = 16\nny = 24\nnz = 16\n"
                            "[[particles.group]]\nname = \"a\"\ncount = 10\n"
                            "[[particles.group]]\nname = \"b\"\ncount = 30\n",
                            "test.toml"),
      options);
  ASSERT_EQ(run.groups.size(), 2U);
  EXPECT_EQ(run.grain_count(), 40);
  EXPECT_EQ(run.groups[1].folder(run.output), fs::path("out") / "groups" / "b");
  EXPECT_EQ(run.settings.flow_mode, FlowMode::Les);
}

TEST(RunSupport, OutputFolderLosesStaleOutputsButKeepsWhatItIsTold) {
  const fs::path dir =
      fs::temp_directory_path() / ("salto_output_folder_np" + std::to_string(Comm().size()));
  if (Comm().is_root()) {
    fs::remove_all(dir);
    fs::create_directories(dir / "groups" / "old");
    for (const char* name : {"jumps.csv", "checkpoint.h5", "notes.txt", "checkpoint.h5.tmp",
                             "checkpoint.h5.tmp-1234.lock", "notes.txt.tmp"})
      std::ofstream(dir / name) << "earlier run\n";
  }
  Comm().barrier();
  {
    const OutputFolder folder(dir, {dir / "checkpoint.h5"}, "salto run test.toml");
    EXPECT_FALSE(fs::exists(dir / "jumps.csv"));                   // salto's, stale
    EXPECT_FALSE(fs::exists(dir / "groups"));                      // an earlier run's groups
    EXPECT_FALSE(fs::exists(dir / "checkpoint.h5.tmp"));           // an interrupted write's
    EXPECT_FALSE(fs::exists(dir / "checkpoint.h5.tmp-1234.lock")); // the MPI-IO layer's
    EXPECT_TRUE(fs::exists(dir / "checkpoint.h5")); // kept: the run continues from it
    EXPECT_TRUE(fs::exists(dir / "notes.txt"));     // not salto's
    EXPECT_TRUE(fs::exists(dir / "notes.txt.tmp")); // not salto's either
    if (Comm().is_root()) {
      std::ifstream lock(dir / FolderLock::kFileName);
      std::string holder;
      std::getline(lock, holder);
      EXPECT_NE(holder.find("pid "), std::string::npos) << holder;
      EXPECT_NE(holder.find("salto run test.toml"), std::string::npos) << holder;
    }
    // The same process may hold its folder again (a sweep run as one LES).
    const OutputFolder again(dir, {}, "salto sweep test.toml");
  }
  Comm().barrier();
  if (Comm().is_root()) fs::remove_all(dir);
  EXPECT_THROW(OutputFolder("/proc/salto_cannot_write_here", {}, "salto run"), InputError);
}
