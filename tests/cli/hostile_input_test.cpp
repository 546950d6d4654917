// The dbugsim binary against hostile and careless input (issue 9's probe): recordings that
// lie, numbers beyond what the world can hold, pictures of huge scenes, outputs that are not
// regular files, endless inputs, settings that would run for days. Every case ends with a
// clear one-line message and a defined exit status, never a crash or a lost file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "cli_support.h"
#include "engine/recording.h"

namespace {

using namespace cli_test;

std::size_t Lines(const std::string& text) { return std::count(text.begin(), text.end(), '\n'); }

// One line on stderr, starting as given.
void ExpectOneLine(const Outcome& outcome, const std::string& start, int status = 2) {
  EXPECT_EQ(outcome.status, status) << outcome.err;
  EXPECT_EQ(Lines(outcome.err), 1u) << outcome.err;
  EXPECT_EQ(outcome.err.rfind(start, 0), 0u) << outcome.err;
}

// Records a run (of the paper scenario unless told) into scratch as NAME.rec, by default named
// after the planner, and returns the recording's path.
std::string Record(const Scratch& scratch, const std::string& planner,
                   const std::string& scenario = "scenarios/paper.yaml", std::string name = "") {
  const std::string rec = scratch / ((name.empty() ? planner : name) + ".rec");
  const Outcome run =
      Dbugsim("run '" + scenario + "' --planner " + planner + " --record '" + rec + "'");
  EXPECT_EQ(run.status, 0) << run.err;
  return rec;
}

// Rewrites a recording with valid checksums after edit changed what it says.
std::string Tampered(const Scratch& scratch, const std::string& rec, const std::string& name,
                     const std::function<void(engine::Recording&)>& edit) {
  engine::Recording recording = engine::ReadRecording(rec).recording;
  edit(recording);
  const std::string path = scratch / name;
  engine::WriteRecording(path, recording);
  return path;
}

void SetEntry(engine::Metadata& metadata, const std::string& key, const std::string& value) {
  for (auto& [k, v] : metadata) {
    if (k == key) v = value;
  }
}

std::string WriteScenario(const Scratch& scratch, const std::string& name,
                          const std::string& text) {
  const std::string path = scratch / name;
  std::ofstream(path) << text;
  return path;
}

// A scenario of the paper's robot with the given goal, duration and obstacles.
std::string Scene(const std::string& goal, double duration, const std::string& obstacles,
                  const std::string& name = "scene") {
  return "name: " + name + "\nduration: " + std::to_string(duration) +
         "\nrobot: {start: {x: 0, y: 0}}\ngoal: " + goal + "\nobstacles: " + obstacles + "\n";
}

// Item 2: verify compares what the run determines beyond the rows.
TEST(HostileInput, VerifyCatchesASummaryOrHeaderThatLies) {
  const Scratch scratch("lies");
  const std::string rec = Record(scratch, "bug0+");
  const std::string summary = Tampered(scratch, rec, "summary.rec", [](engine::Recording& r) {
    SetEntry(*r.summary, "collision_ticks", "0");
  });
  const Outcome a = Dbugsim("replay '" + summary + "' --verify");
  EXPECT_EQ(a.status, 1);
  EXPECT_EQ(a.out, summary + ": summary: collision_ticks differs: recorded 0, replayed 13\n");
  const std::string version = Tampered(scratch, rec, "version.rec", [](engine::Recording& r) {
    SetEntry(r.header.metadata, "program_version", "9.9.9");
  });
  const Outcome b = Dbugsim("replay '" + version + "' --verify");
  EXPECT_EQ(b.status, 1);
  EXPECT_EQ(
      b.out.rfind(version + ": header: program_version differs: recorded 9.9.9, replayed ", 0), 0u)
      << b.out;
  const std::string name = Tampered(scratch, rec, "name.rec", [](engine::Recording& r) {
    SetEntry(r.header.metadata, "scenario_name", "not the paper");
  });
  const Outcome c = Dbugsim("replay '" + name + "' --verify");
  EXPECT_EQ(c.status, 1);
  EXPECT_EQ(c.out,
            name + ": header: scenario_name differs: recorded not the paper, replayed paper\n");
}

// Item 3: rows swapped, dropped or repeated with valid checksums are refused by every reader.
TEST(HostileInput, RowsOutOfOrderMissingOrRepeatedAreRefused) {
  const Scratch scratch("rows");
  const std::string rec = Record(scratch, "bug0-");
  const std::size_t width = engine::ReadRecording(rec).recording.header.fields.size();
  auto rows = [width](engine::Recording& r, std::size_t from, std::size_t to) {
    return std::vector<engine::Value>(r.values.begin() + static_cast<long>(from * width),
                                      r.values.begin() + static_cast<long>(to * width));
  };
  const std::string swapped = Tampered(scratch, rec, "swapped.rec", [&](engine::Recording& r) {
    std::swap_ranges(r.values.begin() + static_cast<long>(64 * width),
                     r.values.begin() + static_cast<long>(128 * width),
                     r.values.begin() + static_cast<long>(128 * width));
  });
  const std::string dropped = Tampered(scratch, rec, "dropped.rec", [&](engine::Recording& r) {
    r.values.erase(r.values.begin() + static_cast<long>(64 * width),
                   r.values.begin() + static_cast<long>(128 * width));
  });
  const std::string repeated = Tampered(scratch, rec, "repeated.rec", [&](engine::Recording& r) {
    const auto copy = rows(r, 64, 128);
    r.values.insert(r.values.begin() + static_cast<long>(128 * width), copy.begin(), copy.end());
  });
  const std::string shortened = Tampered(scratch, rec, "short.rec", [&](engine::Recording& r) {
    r.values.resize(r.values.size() - 64 * width);
  });
  const std::pair<std::string, std::string> cases[] = {
      {swapped, ": row 64 holds tick 128, expected 64 (rows missing, repeated or out of order)"},
      {dropped, ": row 64 holds tick 128, expected 64 (rows missing, repeated or out of order)"},
      {repeated, ": row 128 holds tick 64, expected 128 (rows missing, repeated or out of order)"},
      {shortened, ": the summary says 462 ticks but the recording holds 399 states"},
  };
  for (const auto& [file, message] : cases) {
    for (const char* action : {"--csv out.csv", "--verify", "--info", "--sheet out.png"}) {
      const Outcome replay = Dbugsim("replay '" + file + "' " + action, scratch / "");
      ExpectOneLine(replay, file + message);
    }
  }
  EXPECT_FALSE(fs::exists(scratch / "out.csv"));
}

// Item 4: finite numbers beyond what Box2D's floats hold are refused on load, with the place.
TEST(HostileInput, NumbersBeyondTheWorldAreRefusedWithTheirPlace) {
  const Scratch scratch("huge");
  const std::pair<std::string, std::string> cases[] = {
      {Scene("{x: 4, y: 0}", 15, "[]"), ""},  // sanity: this one loads
      {"name: a\nduration: 15\nrobot: {start: {x: 1e39, y: 0}}\ngoal: {x: 4, y: 0}\n"
       "obstacles: []\n",
       "huge.yaml:3:20: 'x' must be between -10000 and 10000, got 1e39"},
      {Scene("{x: 4, y: 0}", 15, "[{shape: circle, radius: 0.1, motion: {x: \"1e39\", y: \"0\"}}]"),
       "huge.yaml:5:54: 'x' = 1e39 is 1e+39 at t = 0 s, beyond the 10000 m this dbugsim "
       "simulates"},
      {Scene("{x: 4, y: 0}", 15, "[{shape: circle, radius: 1e300, motion: {x: \"1\", y: \"0\"}}]"),
       "huge.yaml:5:37: 'radius' must be at most 10000, got 1e300"},
      {Scene("{x: 4, y: 0}", 15, "[]") + "dt: 5\n",
       "huge.yaml:6:5: 'dt' must be between 1e-06 and 1 s, got 5"},
      {Scene("{x: 4, y: 0}", 15, "[]") + "planner: {bug0: {g1: 1e300}}\n",
       "huge.yaml:6:22: g1 must be in [0, 1e+06], got 1e+300"},
  };
  for (const auto& [text, message] : cases) {
    const std::string path = WriteScenario(scratch, "huge.yaml", text);
    const Outcome run = Dbugsim("run huge.yaml --planner bug0+", scratch / "");
    if (message.empty()) {
      EXPECT_EQ(run.status, 0) << run.err;
      continue;
    }
    ExpectOneLine(run, message);
    EXPECT_EQ(run.err, message + "\n");
  }
}

// Item 5: a recording's settings go through the scenario's validation.
TEST(HostileInput, ImpossibleSettingsInARecordingAreRefusedLikeAScenarios) {
  const Scratch scratch("settings");
  const std::string rec = Record(scratch, "dbug0");
  const std::pair<std::pair<const char*, const char*>, std::string> cases[] = {
      {{"planner.dbug0.population", "3"},
       "planner.dbug0.population: population must be between 4 and 10000, got 3"},
      {{"planner.dbug0.population", "2147483647"},
       "planner.dbug0.population: population must be between 4 and 10000, got 2147483647"},
      {{"planner.dbug0.generations", "-1"},
       "planner.dbug0.generations: generations must be between 0 and 100000, got -1"},
      {{"planner.dbug0.horizon", "0"},
       "planner.dbug0.horizon: horizon must be between 1 and 10000, got 0"},
      {{"planner.dbug0.horizon", "-2"},
       "planner.dbug0.horizon: horizon must be between 1 and 10000, got -2"},
      {{"planner.dbug0.F", "nan"}, "planner.dbug0.F: F must be in (0, 2], got nan"},
      {{"planner.dbug0.bounds.g1.lower", "2"},
       "planner.dbug0.bounds.g1: bounds must be finite with lower <= upper, got [2, 1]"},
      {{"planner.dbug0.population", "99999999999999999999"},
       "bad value '99999999999999999999' for planner.dbug0.population"},
  };
  for (const auto& [entry, message] : cases) {
    const std::string bad = Tampered(scratch, rec, "bad.rec", [&](engine::Recording& r) {
      SetEntry(r.header.metadata, entry.first, entry.second);
    });
    for (const char* action : {"--verify", "--sheet x.png"}) {
      const Outcome replay = Dbugsim("replay '" + bad + "' " + action, scratch / "");
      ExpectOneLine(replay, bad + ": " + message);
      EXPECT_EQ(replay.err, bad + ": " + message + "\n");
    }
  }
}

// Item 6: pictures of large scenes are bounded; counts above the caps are refused.
TEST(HostileInput, PicturesOfHugeScenesAreBoundedAndCountsAreCapped) {
  const Scratch scratch("pictures");
  auto pngSize = [](const std::string& path) {
    const std::string bytes = Slurp(path);
    auto be32 = [&](std::size_t at) {
      return (static_cast<unsigned char>(bytes[at]) << 24) |
             (static_cast<unsigned char>(bytes[at + 1]) << 16) |
             (static_cast<unsigned char>(bytes[at + 2]) << 8) |
             static_cast<unsigned char>(bytes[at + 3]);
    };
    return std::pair<long, long>{be32(16), be32(20)};
  };
  const std::string walker = "[{shape: circle, radius: 0.075, motion: {x: \"2 + t\", y: \"1\"}}]";
  const std::pair<std::string, std::string> scenes[] = {
      {"far.yaml", Scene("{x: 1000, y: 0}", 15, "[]")},
      {"walker.yaml", Scene("{x: 4, y: 0}", 120, walker)},
      {"long.yaml", Scene("{x: 4, y: 0}", 3000, walker)},
      {"named.yaml", Scene("{x: 4, y: 0}", 15, "[]", std::string(1000000, 'n'))},
  };
  for (const auto& [name, text] : scenes) {
    WriteScenario(scratch, name, text);
    const std::string rec =
        Record(scratch, "bug0+", scratch / name, name.substr(0, name.find('.')));
    const std::string png = scratch / (name + ".png");
    const Outcome sheet = Dbugsim("replay '" + rec + "' --sheet '" + png + "' --every 60");
    ASSERT_EQ(sheet.status, 0) << name << ": " << sheet.err;
    const auto [width, height] = pngSize(png);
    EXPECT_LE(width, 2 * 1700) << name;
    EXPECT_LE(width * height, 16'000'000) << name;
  }
  const std::string rec = scratch / "long.rec";
  ExpectOneLine(Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "x.png") + "'"),
                "dbugsim: --sheet: --every 1.5 gives 2000 panels over 3000 s; the limit is 100");
  ExpectOneLine(Dbugsim("replay '" + rec + "' --sheet '" + (scratch / "x.png") + "' --every 30"),
                "dbugsim: --sheet: 100 panels of 972 x 318 pixels make a sheet of 1944 x 15940, "
                "more than the 16000000 pixels of one picture");
  const std::string paper = Record(scratch, "bug0+");
  ExpectOneLine(
      Dbugsim("replay '" + paper + "' --sheet '" + (scratch / "x.png") + "' --every 0.01"),
      "dbugsim: --sheet: --every 0.01 gives 1500 panels over 15 s; the limit is 100");
  ExpectOneLine(
      Dbugsim("replay '" + paper + "' --frames '" + (scratch / "f") + "' --every 1e-9"),
      "dbugsim: --frames: --every 1e-09 gives 12990001000 frames over 12.99 s; the limit is "
      "10000");
  ExpectOneLine(
      Dbugsim("replay '" + paper + "' --gif '" + (scratch / "x.gif") + "' --every 0.001"),
      "dbugsim: --gif: --every 0.001 gives 12991 frames over 12.99 s; the limit is 10000");
  EXPECT_FALSE(fs::exists(scratch / "x.png"));
  EXPECT_FALSE(fs::exists(scratch / "x.gif"));
  // A chosen view; and frames stop at the end of the run (12.99 s), not of the scenario.
  const Outcome view = Dbugsim("replay '" + paper + "' --view 0,-1,2,1 --frames '" +
                               (scratch / "frames") + "' --every 1");
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch / "frames"), fs::directory_iterator()),
            13);
  ExpectOneLine(
      Dbugsim("replay '" + paper + "' --view 2,0,1,1 --sheet '" + (scratch / "y.png") + "'"),
      "dbugsim: --view: X0,Y0,X1,Y1 need X0 < X1 and Y0 < Y1");
}

// Item 7: outputs that are not regular files are written in place, not replaced.
TEST(HostileInput, StreamsFifosAndLinksAreWrittenNotReplaced) {
  const Scratch scratch("targets");
  const std::string rec = Record(scratch, "bug0+");
  const Outcome reference = Dbugsim("replay '" + rec + "' --csv '" + (scratch / "ref.csv") + "'");
  ASSERT_EQ(reference.status, 0);
  const std::string csv = Slurp(scratch / "ref.csv");

  const Outcome toStdout = Dbugsim("replay '" + rec + "' --csv /dev/stdout");
  EXPECT_EQ(toStdout.status, 0) << toStdout.err;
  EXPECT_EQ(toStdout.out, csv);
  EXPECT_TRUE(fs::is_symlink("/dev/stdout"));
  const Outcome dash = Dbugsim("replay '" + rec + "' --csv -");
  EXPECT_EQ(dash.out, csv);

  const std::string fifo = scratch / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string drained = scratch / "drained.csv";
  const int raw =
      std::system(("cat '" + fifo + "' > '" + drained + "' & '" DBUGSIM_BINARY "' replay '" + rec +
                   "' --csv '" + fifo + "'; wait")
                      .c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 0);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(Slurp(drained), csv);

  fs::create_symlink("target.csv", scratch / "link.csv");
  EXPECT_EQ(Dbugsim("replay '" + rec + "' --csv '" + (scratch / "link.csv") + "'").status, 0);
  EXPECT_TRUE(fs::is_symlink(scratch / "link.csv"));
  EXPECT_EQ(Slurp(scratch / "target.csv"), csv);

  ExpectOneLine(Dbugsim("run scenarios/paper.yaml --planner bug0+ --record /dev/stdout"),
                "/dev/stdout: cannot record to a stream or device; give a file name");
}

// Item 8: the outputs of one experiment are committed together.
TEST(HostileInput, AnExperimentThatCannotWriteEveryOutputLeavesTheEarlierOnes) {
  const Scratch scratch("batch");
  std::ofstream(scratch / "runs.csv") << "earlier runs\n";
  fs::create_directories(scratch / "summary.json");  // cannot be written: it is a folder
  const Outcome run = Dbugsim("experiment scenarios/paper.yaml --runs 1 --planners bug0+ --out '" +
                              (scratch / "") + "'");
  EXPECT_EQ(run.status, 2);
  EXPECT_NE(run.err.find("summary.json: cannot write: is a folder"), std::string::npos) << run.err;
  EXPECT_EQ(Slurp(scratch / "runs.csv"), "earlier runs\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch / ""), fs::directory_iterator()), 2);
}

// Item 10: frames are never mixed with an earlier replay's.
TEST(HostileInput, FramesGoOnlyIntoAnEmptyFolderUnlessForced) {
  const Scratch scratch("frames");
  const std::string rec = Record(scratch, "bug0+");
  const std::string frames = scratch / "frames";
  ASSERT_EQ(Dbugsim("replay '" + rec + "' --frames '" + frames + "' --every 0.5").status, 0);
  ASSERT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator()), 26);
  std::ofstream(frames + "/notes.txt") << "mine";
  ExpectOneLine(Dbugsim("replay '" + rec + "' --frames '" + frames + "' --every 3"),
                "dbugsim: --frames: " + frames + " is not empty; give --force");
  const Outcome forced =
      Dbugsim("replay '" + rec + "' --frames '" + frames + "' --every 3 --force");
  ASSERT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(std::distance(fs::directory_iterator(frames), fs::directory_iterator()), 5 + 1);
  EXPECT_TRUE(fs::exists(frames + "/frame_00004.png"));
  EXPECT_FALSE(fs::exists(frames + "/frame_00005.png"));
  EXPECT_EQ(Slurp(frames + "/notes.txt"), "mine");
}

// Item 11: endless inputs cost no more than the limit (tests/engine/file_input_test.cpp reads
// an endless pipe); what is not a file is named for what it is.
TEST(HostileInput, EndlessInputsStopAtTheLimit) {
  ExpectOneLine(Dbugsim("run /dev/zero --planner bug0+"),
                "/dev/zero: is a character device, not a scenario file");
  ExpectOneLine(Dbugsim("replay /dev/zero --csv x.csv"),
                "/dev/zero: is a character device, not a recording");
  ExpectOneLine(Dbugsim("run scenarios --planner bug0+"),
                "scenarios: is a folder, not a scenario file");
}

// Item 12: work is estimated before it starts and refused above the budget.
TEST(HostileInput, RunsThatWouldTakeDaysAreRefusedBeforeTheyStart) {
  const Scratch scratch("budget");
  const Outcome run = Dbugsim(
      "run scenarios/paper.yaml --planner dbug0 --population 10000 --generations 100000 "
      "--horizon 10000");
  ExpectOneLine(run,
                "scenarios/paper.yaml: planner.dbug0: population 10000 x (generations 100000 "
                "+ 1) x horizon 10000 x 8 bodies");
  EXPECT_NE(run.err.find("--no-work-budget"), std::string::npos);
  ExpectOneLine(Dbugsim("experiment scenarios/paper.yaml --runs 1 --population 1000 "
                        "--generations 1000"),
                "scenarios/paper.yaml: planner.dbug0: population 1000");
  const std::string rec = Record(scratch, "dbug0");
  const std::string costly = Tampered(scratch, rec, "costly.rec", [](engine::Recording& r) {
    SetEntry(r.header.metadata, "planner.dbug0.population", "10000");
    SetEntry(r.header.metadata, "planner.dbug0.generations", "100000");
  });
  ExpectOneLine(Dbugsim("replay '" + costly + "' --verify"),
                costly + ": planner.dbug0: population 10000");
  // Expressions: 400 obstacles of 996 characters over 20,000 ticks, refused before evaluating.
  std::string obstacles = "\n";
  const std::string longX = "1" + std::string(995, ' ');
  for (int k = 0; k < 400; ++k) {
    obstacles += "  - {shape: circle, radius: 0.1, motion: {x: \"" + longX + "\", y: \"5\"}}\n";
  }
  WriteScenario(scratch, "slow.yaml", Scene("{x: 4, y: 0}", 600, obstacles) + "dt: 0.03\n");
  const Outcome slow = Dbugsim("run slow.yaml --planner bug0+", scratch / "");
  ExpectOneLine(slow,
                "slow.yaml:6:3: evaluating the motion expressions at each of the 20001 ticks");
  EXPECT_NE(slow.err.find("--no-work-budget"), std::string::npos);
  // Those who mean it can.
  EXPECT_EQ(Dbugsim("run scenarios/paper.yaml --planner dbug0 --population 200 --generations 1000 "
                    "--horizon 10 --no-work-budget --json")
                .status,
            0);
}

// Item 13: more workers than cores only cost memory.
TEST(HostileInput, JobsAreCappedAtTheCores) {
  const Outcome many =
      Dbugsim("experiment scenarios/paper.yaml --runs 2 --planners bug0+ --jobs 64");
  EXPECT_EQ(many.status, 0) << many.err;
  EXPECT_EQ(many.err.rfind("dbugsim: --jobs 64 is more than the ", 0), 0u) << many.err;
  ExpectOneLine(Dbugsim("experiment scenarios/paper.yaml --jobs 0"),
                "dbugsim: --jobs: must be at least 1");
}

// Item 14: seeds are whole numbers from 0 to 2^64 - 1, nothing else.
TEST(HostileInput, SeedsThatAreNotWholeNumbersInRangeAreRefused) {
  for (const char* seed : {"-1", "18446744073709551616", "abc", "1.5", ""}) {
    ExpectOneLine(
        Dbugsim(std::string("run scenarios/paper.yaml --planner dbug0 --seed '") + seed + "'"),
        std::string("dbugsim: --seed: expected a whole number from 0 to "
                    "18446744073709551615, got '") +
            seed + "'");
  }
  ExpectOneLine(Dbugsim("experiment scenarios/paper.yaml --seed-base -1"),
                "dbugsim: --seed-base: expected a whole number");
  EXPECT_EQ(Dbugsim("run scenarios/paper.yaml --planner bug0+ --seed 18446744073709551615").status,
            0);
}

// Item 15: one line per problem, in the `dbugsim: --option: problem` form, user text escaped.
TEST(HostileInput, UsageErrorsAreOneLineAndUserTextIsEscaped) {
  const std::pair<const char*, const char*> cases[] = {
      {"run scenarios/paper.yaml --planner bug1", "dbugsim: --planner: no planner bug1 (bug0+, "},
      {"run scenarios/paper.yaml", "dbugsim: --planner: is required"},
      {"", "dbugsim: a command is required"},
      {"experiment scenarios/paper.yaml --runs abc",
       "dbugsim: --runs: cannot read 'abc' as a number"},
      {"run a b --planner bug0+", "dbugsim: unexpected argument 'b'"},
      {"run scenarios/paper.yaml --planner bug0+ --wat", "dbugsim: --wat: unknown option"},
      {"run scenarios/paper.yaml --planner bug0+ --bound-s 1", "dbugsim: --bound-s: "},
  };
  for (const auto& [arguments, start] : cases) ExpectOneLine(Dbugsim(arguments), start);

  const Scratch scratch("escape");
  WriteScenario(scratch, "key.yaml", "name: a\n\"du\\nration\": 15\n");
  ExpectOneLine(Dbugsim("run key.yaml --planner bug0+", scratch / ""),
                "key.yaml:2:1: unknown key 'du\\nration' in the scenario");
  WriteScenario(scratch, "red.yaml", Scene("{x: 4, y: 0}", 15, "[]", "\"\\e[31mred\""));
  const Outcome red = Dbugsim("run red.yaml --planner bug0+", scratch / "");
  EXPECT_EQ(red.status, 0);
  EXPECT_EQ(red.out.find('\x1b'), std::string::npos);
  EXPECT_NE(red.out.find("scenario        \\x1b[31mred"), std::string::npos) << red.out;
}

// Item 16: identical values have no spread.
TEST(HostileInput, TablesOfIdenticalValuesShowNoSpread) {
  const Outcome run = Dbugsim("experiment scenarios/paper.yaml --runs 3 --planners bug0+");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.find("e-1"), std::string::npos) << run.out;
}

// Item 17: a scripted jump between ticks is worth a warning; the run goes on.
TEST(HostileInput, AnObstacleThatJumpsBetweenTicksIsWarnedAbout) {
  const Scratch scratch("jump");
  WriteScenario(scratch, "jump.yaml",
                Scene("{x: 4, y: 0}", 15,
                      "[{shape: circle, radius: 0.1, motion: {x: \"1/(t-5)\", y: \"3\"}}]"));
  const Outcome run = Dbugsim("run jump.yaml --planner bug0+ --json", scratch / "");
  EXPECT_EQ(run.status, 0);
  // 1/(t - 5) passes 100 m/s between 4.89 s and 4.92 s, on its way to the jump at 5 s.
  ExpectOneLine(run,
                "jump.yaml:5:50: warning: obstacle 1 moves 3.40909 m between t = 4.89 s and "
                "t = 4.92 s (113.636 m/s, faster than 100 m/s",
                0);
}

}  // namespace
