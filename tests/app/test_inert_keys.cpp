// Keys a scene sets that nothing it simulates reads are named, with why;
// a scene at its defaults, or whose keys all take part, names none.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "app/inert_keys.hpp"

using namespace salto;

namespace {

std::vector<InertKey> inert(const std::string& text) {
  RunOptions options;
  options.output_dir = (std::filesystem::temp_directory_path() / "salto_inert_keys").string();
  return inert_keys(prepare_scene(CaseFile::from_string(text, "test.toml"), options));
}

const InertKey* find(const std::vector<InertKey>& keys, const std::string& key) {
  const auto it =
      std::find_if(keys.begin(), keys.end(), [&](const InertKey& k) { return k.key == key; });
  return it == keys.end() ? nullptr : &*it;
}

} // namespace

TEST(InertKeys, NoneInAScenewhoseKeysAllTakePart) {
  EXPECT_TRUE(inert("[flow]\nmode = \"loglaw\"\n[particles]\ncount = 10\n").empty());
  EXPECT_TRUE(inert("[flow]\nre_tau = 180.0\n[flow.sgs]\ncs = 0.12\n").empty());
}

TEST(InertKeys, AnLesKeyInALogLawRunIsNamedWithItsMode) {
  const auto keys = inert("[flow]\nmode = \"loglaw\"\nre_tau = 395.0\n[particles]\ncount = 10\n");
  const InertKey* k = find(keys, "flow.re_tau");
  ASSERT_NE(k, nullptr);
  EXPECT_NE(k->why.find("log-law"), std::string::npos) << k->why;
}

TEST(InertKeys, AModelsConstantUnderAnotherModelIsNamed) {
  const auto keys = inert("[flow.sgs]\nmodel = \"wale\"\ncs = 0.12\n");
  const InertKey* k = find(keys, "flow.sgs.cs");
  ASSERT_NE(k, nullptr);
  EXPECT_NE(k->why.find("smagorinsky"), std::string::npos) << k->why;
  EXPECT_EQ(find(keys, "flow.sgs.model"), nullptr);
}

TEST(InertKeys, AForcesCoefficientWithoutTheForceIsNamed) {
  const auto keys = inert("[flow]\nmode = \"loglaw\"\n[particles]\ncount = 10\nc_l = 0.3\n"
                          "forces = [\"weight\", \"drag\"]\n");
  EXPECT_NE(find(keys, "particles.c_l"), nullptr);
}
