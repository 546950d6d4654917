// MCAP export checked with the MCAP project's own reader (@mcap/core, tools/mcap/check.mjs):
// the header, the schemas, the channels, the messages per topic and their first and last log
// times against the recording, a seek, and every CRC.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_support.h"

namespace {

using cli_test::Dbugsim;
using cli_test::Scratch;
using cli_test::Slurp;

// What the official reader says of a file (it checks CRCs as it reads; status != 0 on failure).
nlohmann::json Check(const std::string& mcap, double seekSeconds, const Scratch& scratch) {
  const std::string command = "node '" DBUGSIM_SOURCE_DIR "/tools/mcap/check.mjs' '" + mcap + "' " +
                              std::to_string(std::llround(seekSeconds * 1e9)) + " >'" +
                              (scratch / "check.json") + "' 2>'" + (scratch / "check.err") + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << Slurp(scratch / "check.err");
  return nlohmann::json::parse(Slurp(scratch / "check.json"));
}

// The recording's per-tick times, from its CSV export.
std::vector<double> Times(const std::string& recording) {
  const auto csv = Dbugsim("replay " + recording + " --csv -");
  EXPECT_EQ(csv.status, 0) << csv.err;
  std::istringstream rows(csv.out);
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line.substr(0, 12), "tick,time_s,");
  std::vector<double> times;
  while (std::getline(rows, line)) {
    const auto comma = line.find(',');
    times.push_back(std::stod(line.substr(comma + 1, line.find(',', comma + 1) - comma - 1)));
  }
  return times;
}

void ExpectConforms(const std::string& scenario, const std::string& planner, bool lidar,
                    const std::string& model = "differential_drive") {
  const Scratch scratch("mcap_" + planner.substr(0, planner.find(':')));
  const std::string recording = scratch / "run.rec", mcap = scratch / "run.mcap";
  const auto run = Dbugsim("run " + scenario + " --planner " + planner + " --record " + recording +
                           " --record-mcap " + (scratch / "direct.mcap"));
  ASSERT_EQ(run.status, 0) << run.err;
  const auto replay = Dbugsim("replay " + recording + " --mcap " + mcap);
  ASSERT_EQ(replay.status, 0) << replay.err;
  // The run writes what the replay of its recording writes.
  EXPECT_EQ(Slurp(scratch / "direct.mcap"), Slurp(mcap));

  const std::vector<double> times = Times(recording);
  ASSERT_GT(times.size(), 10u);
  const double seek = times[times.size() / 2];
  const nlohmann::json found = Check(mcap, seek, scratch);
  EXPECT_EQ(found["header"]["profile"], "");
  EXPECT_EQ(found["header"]["library"].get<std::string>().substr(0, 8), "dbugsim ");

  std::vector<std::string> topics = {"/world", "/tf", "/planner"};
  std::vector<std::string> schemas = {"foxglove.SceneUpdate", "foxglove.FrameTransform",
                                      "dbugsim.PlannerValues"};
  if (lidar) {
    topics.insert(topics.begin() + 2, "/lidar");
    schemas.insert(schemas.begin() + 2, "foxglove.LaserScan");
  }
  ASSERT_EQ(found["schemas"].size(), schemas.size());
  ASSERT_EQ(found["channels"].size(), topics.size());
  for (std::size_t i = 0; i < topics.size(); ++i) {
    EXPECT_EQ(found["schemas"][i]["name"], schemas[i]);
    EXPECT_EQ(found["schemas"][i]["encoding"], "jsonschema");
    EXPECT_EQ(found["channels"][i]["topic"], topics[i]);
    EXPECT_EQ(found["channels"][i]["schema"], schemas[i]);
    EXPECT_EQ(found["channels"][i]["messageEncoding"], "json");
    // A message per recorded state, at the simulation clock's times.
    const auto& topic = found["topics"][topics[i]];
    EXPECT_EQ(topic["count"].get<std::size_t>(), times.size()) << topics[i];
    EXPECT_EQ(topic["first"], std::to_string(std::llround(times.front() * 1e9))) << topics[i];
    EXPECT_EQ(topic["last"], std::to_string(std::llround(times.back() * 1e9))) << topics[i];
  }
  EXPECT_EQ(found["channels"][topics.size() - 1]["metadata"]["planner"],
            planner.substr(0, planner.find(':')));
  EXPECT_EQ(found["channels"][topics.size() - 1]["metadata"]["robot_model"], model);
  EXPECT_EQ(found["statistics"]["messageCount"], std::to_string(times.size() * topics.size()));
  EXPECT_EQ(found["statistics"]["end"], std::to_string(std::llround(times.back() * 1e9)));
  EXPECT_EQ(found["chunkIndexes"], found["statistics"]["chunkCount"]);
  // Seeking through the index finds every message from that time on.
  std::size_t later = 0;
  for (const double t : times) later += std::llround(t * 1e9) >= std::llround(seek * 1e9);
  EXPECT_EQ(found["fromSeek"].get<std::size_t>(), later * topics.size());
  EXPECT_EQ(found["streamRecords"]["Message"].get<std::size_t>(), times.size() * topics.size());
  EXPECT_EQ(found["streamRecords"]["DataEnd"], 1);
  EXPECT_EQ(found["streamRecords"]["Footer"], 1);
}

TEST(Mcap, ThePaperRunReadsWithTheOfficialReader) {
  ExpectConforms(DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml", "dbug0", false);
}

TEST(Mcap, AHolonomicRunNamesItsModel) {
  ExpectConforms(DBUGSIM_SOURCE_DIR "/scenarios/paper.yaml", "orca:holonomic", false, "holonomic");
}

TEST(Mcap, ALidarRunHasItsScans) {
  ExpectConforms(DBUGSIM_SOURCE_DIR "/scenarios/corridor.yaml", "bug0+", true);
}

TEST(Mcap, ADamagedRecordingIsRefusedAndNoFileIsWritten) {
  const Scratch scratch("mcap_damaged");
  std::ofstream(scratch / "bad.rec") << "not a recording";
  const auto replay =
      Dbugsim("replay " + (scratch / "bad.rec") + " --mcap " + (scratch / "out.mcap"));
  EXPECT_EQ(replay.status, 2);
  EXPECT_NE(replay.err.find(scratch / "bad.rec"), std::string::npos) << replay.err;
  EXPECT_FALSE(std::filesystem::exists(scratch / "out.mcap"));
}

}  // namespace
