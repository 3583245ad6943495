// The skein executable's verbs, run as a user would run them: exit codes, messages, outputs.
#include "skein/io/session_json.h"

#include "support/test_output.h"
#include "support/test_paths.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path kSessions = fs::path(skein::testing::testDataDir()) / "sessions";

struct Result {
  int code = -1;
  bool signaled = false;
  std::string output;  // stdout and stderr
};

// Runs skein with `args`; `shell` is put before it (e.g. "ulimit -f 2; "), in /bin/sh.
Result run(const std::string& args, const std::string& shell = "") {
  const std::string command =
      shell + std::string(skein::testing::skeinExe()) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    return r;
  }
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    r.output += buffer.data();
  }
  const int status = pclose(pipe);
  r.signaled = WIFSIGNALED(status);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = skein::testing::freshTestDir(); }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes a session file into the test folder.
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const char* kStrokeSession = R"({"skein_session": 1, "layers": [{"name": "base"}], "events": [
  {"type": "camera", "eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 1, 0],
   "fov_y_deg": 40, "viewport": [1280, 800]},
  %STROKE%]})";

std::string withStroke(const std::string& stroke) {
  std::string s = kStrokeSession;
  s.replace(s.find("%STROKE%"), 8, stroke);
  return s;
}

TEST_F(Cli, ReplayWritesTheModelWithGeometryOnThePlaneUnderTheStroke) {
  const fs::path model = dir_ / "model.json";
  const Result r = run("replay " + (kSessions / "plane_basic.json").string() + " --out " +
                       model.string() + " --export " + (dir_ / "m.obj").string());
  ASSERT_EQ(r.code, 0) << r.output;
  nlohmann::json m;
  std::ifstream(model) >> m;
  EXPECT_EQ(m.at("skein_model"), 1);
  ASSERT_EQ(m.at("curves").size(), 3U);
  const nlohmann::json& c1 = m["curves"][0];
  EXPECT_EQ(c1.at("id"), "c1");
  EXPECT_EQ(c1.at("layer"), "base");
  EXPECT_EQ(c1.at("tool"), "plane");
  EXPECT_EQ(c1.at("type"), "planar");
  EXPECT_EQ(c1.at("closed"), false);
  // Independent check with a pinhole written out by hand: the eye at (0, 0, 5) looks down -z,
  // fov 40, 1280 x 800, so the focal length is 400 / tan(20 deg) pixels and a point (x, y, 0)
  // appears at (640 + f x / 5, 400 - f y / 5). The stroke is inked: its fitted curve, seen
  // there, runs from the first pixel to the last and passes through every sample (four clean
  // samples: within half a pixel).
  const double f = 400.0 / std::tan(20.0 * M_PI / 180.0);
  const std::vector<std::array<double, 2>> pixels = {
      {100, 200}, {104, 203}, {180, 260}, {300, 330}};
  std::vector<std::array<double, 2>> curve;
  for (const nlohmann::json& p : c1.at("points")) {
    EXPECT_NEAR(p[2].get<double>(), 0.0, 1e-12);
    curve.push_back({640.0 + f * p[0].get<double>() / 5.0, 400.0 - f * p[1].get<double>() / 5.0});
  }
  ASSERT_GE(curve.size(), 2U);
  const auto distanceToCurve = [&](const std::array<double, 2>& q) {
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
      const double dx = curve[i + 1][0] - curve[i][0];
      const double dy = curve[i + 1][1] - curve[i][1];
      const double len2 = dx * dx + dy * dy;
      const double t =
          len2 > 0
              ? std::clamp(((q[0] - curve[i][0]) * dx + (q[1] - curve[i][1]) * dy) / len2, 0.0, 1.0)
              : 0.0;
      best = std::min(best, std::hypot(q[0] - curve[i][0] - t * dx, q[1] - curve[i][1] - t * dy));
    }
    return best;
  };
  EXPECT_LE(std::hypot(curve.front()[0] - 100, curve.front()[1] - 200), 0.5);
  EXPECT_LE(std::hypot(curve.back()[0] - 300, curve.back()[1] - 330), 0.5);
  for (const std::array<double, 2>& px : pixels) {
    EXPECT_LE(distanceToCurve(px), 0.5);
  }
  EXPECT_TRUE(c1.at("data").contains("ink.spline"));
  // Timings for each stroke event (indices 1, 2 and 6 of the file).
  ASSERT_EQ(m.at("events").size(), 3U);
  EXPECT_EQ(m["events"][2].at("index"), 6);
  EXPECT_TRUE(m["events"][0].at("stages").contains("ink"));
  EXPECT_GE(m["events"][0].at("ms").get<double>(), 0.0);
  EXPECT_EQ(m.at("meshes").size(), 2U);
  EXPECT_TRUE(fs::file_size(dir_ / "m.obj") > 0);
}

TEST_F(Cli, ReplayIsDeterministicAcrossRuns) {
  const fs::path a = dir_ / "a.json";
  const fs::path b = dir_ / "b.json";
  const std::string session = (kSessions / "plane_basic.json").string();
  ASSERT_EQ(run("replay " + session + " --out " + a.string()).code, 0);
  ASSERT_EQ(run("replay " + session + " --out " + b.string()).code, 0);
  nlohmann::json ma;
  nlohmann::json mb;
  std::ifstream(a) >> ma;
  std::ifstream(b) >> mb;
  ma.erase("events");  // timings differ from run to run
  mb.erase("events");
  EXPECT_EQ(ma.dump(), mb.dump());
}

TEST_F(Cli, BadInputExitsWithCode2AndNamesTheProblem) {
  struct Case {
    std::string name;
    std::string text;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"invalid.json", "{\"skein_session\": 1, \"events\": [", "invalid JSON at line 1"},
      {"one_point.json",
       withStroke(
           R"({"type": "stroke", "tool": "plane", "plane": {"point": [0,0,0], "normal": [0,0,1]}, "points": [[1, 2]]})"),
       "events[1].points: stroke: expected at least 2 points, found 1"},
      {"tool.json",
       withStroke(R"({"type": "stroke", "tool": "lasso", "points": [[1, 2], [3, 4]]})"),
       "events[1].tool: unknown tool 'lasso'"},
      {"normal.json",
       withStroke(
           R"({"type": "stroke", "tool": "plane", "plane": {"point": [0,0,0], "normal": [0,0,0]}, "points": [[1, 2], [3, 4]]})"),
       "plane.normal"},
      {"camera.json",
       R"({"skein_session": 1, "events": [{"type": "camera", "eye": [1, 1, 1], "target": [1, 1, 1]}]})",
       "events[0]: camera: eye and target coincide"},
      {"mesh.json",
       R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": "nowhere.obj"}]}]})",
       "nowhere.obj: mesh file not found"},
      {"broken_mesh.json",
       R"({"skein_session": 1, "layers": [{"name": "base", "meshes": [{"source": ")" +
           (fs::path(skein::testing::testDataDir()) / "meshes/bad_index.obj").string() +
           R"("}]}]})",
       "bad_index.obj"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path session = write(c.name, c.text);
    const Result r = run("replay " + session.string() + " --out " + (dir_ / "out.json").string());
    EXPECT_FALSE(r.signaled);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.name), std::string::npos) << r.output;  // names the file
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  }
  EXPECT_EQ(run("replay " + (dir_ / "missing.json").string() + " --out x.json").code, 2);
  EXPECT_EQ(run("replay").code, 2);                                               // no session
  EXPECT_EQ(run("replay " + (kSessions / "plane_basic.json").string()).code, 2);  // no --out
  EXPECT_EQ(
      run("render " + (kSessions / "plane_basic.json").string() + " --out x.png --width 0").code,
      2);
}

TEST_F(Cli, OtherFailuresExitWithCode1) {
  const Result r = run("replay " + (kSessions / "plane_basic.json").string() +
                       " --out /nonexistent_dir/model.json");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("/nonexistent_dir/model.json"), std::string::npos) << r.output;
}

TEST_F(Cli, EveryVerbHasHelp) {
  for (const char* verb : {"replay", "render", "export", "bench"}) {
    SCOPED_TRACE(verb);
    const Result r = run(std::string(verb) + " --help");
    EXPECT_EQ(r.code, 0) << r.output;
    if (std::string(verb) != "bench") {
      EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
    }
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
  }
  const Result top = run("--help");
  EXPECT_EQ(top.code, 0);
  EXPECT_NE(top.output.find("skein replay SESSION"), std::string::npos) << top.output;
}

TEST_F(Cli, BenchSkippyRejectsAnUnknownScene) {
  const Result r = run("bench skippy --quick --scene Atlantis");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("Atlantis"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Kraken"), std::string::npos) << r.output;  // the names it knows
}

// The benchmark gate fails on a ratio above its baseline and passes below it; a missing or
// malformed baseline is bad input that names the file. The baselines here are far from any real
// ratio (the ray layer's is about 1 on any machine: Skein's query over bare Embree's).
TEST_F(Cli, BenchGateFailsAboveTheBaselineAndNamesABadBaseline) {
  const auto baseline = [this](const std::string& name, double ratio) {
    return write(name, R"({"tolerance": 0.3, "ratios": {"ray/first_hit": )" +
                           std::to_string(ratio) + "}}")
        .string();
  };
  const Result low =
      run("bench gate --quick --only ray/first_hit --baseline " + baseline("low.json", 1e-3));
  EXPECT_EQ(low.code, 1) << low.output;
  EXPECT_NE(low.output.find("REGRESSION"), std::string::npos) << low.output;
  const Result high =
      run("bench gate --quick --only ray/first_hit --baseline " + baseline("high.json", 1e3));
  EXPECT_EQ(high.code, 0) << high.output;
  EXPECT_NE(high.output.find("benchmark gate: OK"), std::string::npos) << high.output;

  const Result missing = run("bench gate --baseline " + (dir_ / "none.json").string());
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_NE(missing.output.find("none.json"), std::string::npos) << missing.output;
  const Result broken = run("bench gate --baseline " + write("broken.json", "{").string());
  EXPECT_EQ(broken.code, 2) << broken.output;
  EXPECT_NE(broken.output.find("broken.json is not JSON"), std::string::npos) << broken.output;
  const Result negative = run("bench gate --baseline " + baseline("negative.json", -1.0));
  EXPECT_EQ(negative.code, 2) << negative.output;
  EXPECT_NE(negative.output.find("should be a positive number"), std::string::npos)
      << negative.output;
}

TEST_F(Cli, ExportWritesCurvesAsPolylines) {
  const fs::path obj = dir_ / "model.obj";
  const Result r =
      run("export " + (kSessions / "plane_basic.json").string() + " --out " + obj.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(obj);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("o c1\n"), std::string::npos);
  EXPECT_NE(text.find("o c3\n"), std::string::npos);
  EXPECT_NE(text.find("\nl "), std::string::npos);
  EXPECT_NE(text.find("o m2\n"), std::string::npos);
}

TEST_F(Cli, ExportWritesEveryFormatFromItsExtension) {
  const std::string session = (kSessions / "plane_basic.json").string();
  // Each format's file starts as its specification says (no extension: OBJ, as before).
  struct Format {
    std::string name;
    std::string start;
    std::string format;
  };
  const std::vector<Format> formats = {{"m.ply", "ply\nformat ascii 1.0\n", "ply"},
                                       {"m.glb", "glTF", "glb"},
                                       {"m.step", "ISO-10303-21;", "step"},
                                       {"m.STP", "ISO-10303-21;", "step"},
                                       {"m.igs", "", "iges"},
                                       {"m.iges", "", "iges"},
                                       {"m.obj", "# Skein model export\n", "obj"},
                                       {"model", "# Skein model export\n", "obj"}};
  for (const auto& [name, start, format] : formats) {
    SCOPED_TRACE(name);
    const Result r = run("export " + session + " --out " + (dir_ / name).string());
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string text = fileText(dir_ / name);
    EXPECT_EQ(text.substr(0, start.size()), start);
    // OpenCASCADE's statistics stay off the output: one line, naming the file.
    EXPECT_EQ(r.output, "exported " + (dir_ / name).string() + " (" + format + ")\n");
  }
  // IGES: 80-column records, the start section first.
  const std::string iges = fileText(dir_ / "m.igs");
  ASSERT_GT(iges.size(), 80U);
  EXPECT_EQ(iges[72], 'S');
  EXPECT_EQ(iges[80], '\n');
  // The --export of replay takes the same formats.
  const Result replayed = run("replay " + session + " --out " + (dir_ / "model.json").string() +
                              " --export " + (dir_ / "r.step").string());
  ASSERT_EQ(replayed.code, 0) << replayed.output;
  EXPECT_EQ(fileText(dir_ / "r.step"), fileText(dir_ / "m.step"));  // deterministic bytes
}

TEST_F(Cli, ExportRefusesUnknownExtensionsAndFormatsWithNothingToWrite) {
  const std::string session = (kSessions / "plane_basic.json").string();
  const Result unknown = run("export " + session + " --out " + (dir_ / "m.fbx").string());
  EXPECT_EQ(unknown.code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("m.fbx: expected an export file extension (.obj .ply .glb .step "
                                ".stp .iges .igs .vtu), found \".fbx\""),
            std::string::npos)
      << unknown.output;
  // A session with no volumes has no hexahedra for a VTK grid.
  const Result vtu = run("export " + session + " --out " + (dir_ / "m.vtu").string());
  EXPECT_EQ(vtu.code, 2) << vtu.output;
  EXPECT_NE(vtu.output.find("m.vtu: VTU export: expected a volume with hexahedral elements, "
                            "found no volumes"),
            std::string::npos)
      << vtu.output;
  // replay refuses a bad --export before writing anything.
  const Result replayed = run("replay " + session + " --out " + (dir_ / "model.json").string() +
                              " --export " + (dir_ / "m.dae").string());
  EXPECT_EQ(replayed.code, 2) << replayed.output;
  EXPECT_NE(replayed.output.find("m.dae: expected an export file extension"), std::string::npos)
      << replayed.output;
  EXPECT_TRUE(fs::is_empty(dir_));
  // --format overrides the extension; an unknown one is a usage error.
  ASSERT_EQ(run("export " + session + " --format ply --out " + (dir_ / "m.txt").string()).code, 0);
  EXPECT_EQ(fileText(dir_ / "m.txt").substr(0, 4), "ply\n");
  EXPECT_EQ(run("export " + session + " --format fbx --out " + (dir_ / "x.fbx").string()).code, 2);
}

TEST_F(Cli, ExportWritesASketchbookPageAsSvg) {
  const std::string session = (kSessions / "sketchbook_pages.json").string();
  const fs::path svg = dir_ / "page1.svg";
  const Result r = run("export " + session + " --page 1 --out " + svg.string());
  ASSERT_EQ(r.code, 0) << r.output;
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_NE(text.find("<path id=\"c1\" stroke-width=\""), std::string::npos);
  EXPECT_NE(text.find("<path id=\"c2\""), std::string::npos);
  EXPECT_EQ(text.find("<path id=\"c3\""), std::string::npos);  // on page 2
  // The current page (2) by default, with --format.
  const fs::path current = dir_ / "current.out";
  ASSERT_EQ(run("export " + session + " --format svg --out " + current.string()).code, 0);
  std::ifstream in2(current);
  const std::string text2((std::istreambuf_iterator<char>(in2)), std::istreambuf_iterator<char>());
  EXPECT_NE(text2.find("<path id=\"c3\""), std::string::npos);
  // Bad pages: exit 2, nothing written.
  const Result none = run("export " + session + " --page 5 --out " + (dir_ / "x.svg").string());
  EXPECT_EQ(none.code, 2);
  EXPECT_NE(none.output.find("page 5: no such page; the sketchbook's pages are 1, 2"),
            std::string::npos)
      << none.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.svg"));
  EXPECT_EQ(run("export " + session + " --page 1 --out " + (dir_ / "x.obj").string()).code, 2);
  EXPECT_EQ(run("export " + session + " --format pdf --out " + (dir_ / "x.pdf").string()).code, 2);
}

// The width and height in a PNG's IHDR chunk.
std::pair<int, int> pngSize(const fs::path& png) {
  std::ifstream in(png, std::ios::binary);
  std::array<unsigned char, 24> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (header[1] != 'P' || header[2] != 'N' || header[3] != 'G') {
    return {-1, -1};
  }
  const auto be = [&](int o) {
    return (header[o] << 24) | (header[o + 1] << 16) | (header[o + 2] << 8) | header[o + 3];
  };
  return {be(16), be(20)};
}

TEST_F(Cli, RenderDefaultsToTheLastCamerasViewport) {
  const fs::path png = dir_ / "replayed.png";
  const Result r = run("replay " + (kSessions / "plane_basic.json").string() + " --out " +
                       (dir_ / "m.json").string() + " --render " + png.string());
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(pngSize(png), std::make_pair(640, 400));  // the session's last camera event
}

TEST_F(Cli, RenderWritesAPngOfTheRequestedSize) {
  const fs::path png = dir_ / "view.png";
  const Result r = run("render " + (kSessions / "plane_basic.json").string() + " --out " +
                       png.string() + " --width 320 --height 200");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(pngSize(png), std::make_pair(320, 200));
}

// A disk that is full after 1 KiB, for the run: writes fail with EFBIG ("File too large").
const std::string kFullDisk = "trap '' XFSZ; ulimit -f 2; ";

TEST_F(Cli, AFullDiskLeavesTheOldOutputsAndFailsWithTheReason) {
  const std::string session = (kSessions / "plane_basic.json").string();
  const fs::path model = write("model.json", "the old model\n");
  const Result r = run("replay " + session + " --out " + model.string(), kFullDisk);
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("model.json: cannot write (File too large)"), std::string::npos)
      << r.output;
  EXPECT_EQ(fileText(model), "the old model\n");
  // render no longer reports success for a truncated PNG.
  const fs::path png = write("view.png", "the old picture\n");
  const Result rendered = run("render " + session + " --out " + png.string(), kFullDisk);
  EXPECT_EQ(rendered.code, 1) << rendered.output;
  EXPECT_EQ(rendered.output.find("rendered"), std::string::npos) << rendered.output;
  EXPECT_EQ(fileText(png), "the old picture\n");
  const Result exported = run("export " + session + " --out /dev/full");
  EXPECT_EQ(exported.code, 1) << exported.output;
  EXPECT_NE(exported.output.find("/dev/full: cannot write (No space left on device)"),
            std::string::npos)
      << exported.output;
  // Nothing else was left in the folder: no temporary files.
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) {
    ++files;
  }
  EXPECT_EQ(files, 2U);
}

TEST_F(Cli, AFailedExportLeavesNoneOfTheOutputs) {
  const std::string session = (kSessions / "plane_basic.json").string();
  const fs::path model = dir_ / "model.json";
  const fs::path png = dir_ / "view.png";
  for (const std::string& failing : {std::string(" --export /dev/full --render ") + png.string(),
                                     " --render /dev/full --export " + (dir_ / "m.obj").string(),
                                     " --export " + (dir_ / "no" / "such" / "m.obj").string()}) {
    SCOPED_TRACE(failing);
    const Result r = run("replay " + session + " --out " + model.string() + failing);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_FALSE(fs::exists(model)) << r.output;
    EXPECT_FALSE(fs::exists(png));
    EXPECT_FALSE(fs::exists(dir_ / "m.obj"));
    EXPECT_TRUE(fs::is_empty(dir_)) << "temporary files were left behind";
  }
}

TEST_F(Cli, AnOutputThatIsTheInputOrAnotherOutputIsRefused) {
  const fs::path session = write("s.json", fileText(kSessions / "plane_basic.json"));
  fs::create_directories(dir_ / "sub");
  const std::string original = fileText(session);
  const std::string mesh = (fs::path(skein::testing::testDataDir()) / "meshes").string();
  struct Case {
    std::string args;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"replay " + session.string() + " --out " + session.string(), "the input itself"},
      {"replay " + session.string() + " --out " + (dir_ / "sub" / ".." / "s.json").string(),
       "the input itself"},
      {"render " + session.string() + " --out " + session.string(), "the input itself"},
      {"export " + session.string() + " --out " + session.string(), "the input itself"},
      {"replay " + session.string() + " --out " + (dir_ / "m.json").string() + " --export " +
           (dir_ / "." / "m.json").string(),
       "--export " + (dir_ / "." / "m.json").string() + ": expected a file other than --out's"},
      {"replay " + session.string() + " --out " + (dir_ / "m.json").string() + " --render " +
           (dir_ / "m.json").string(),
       "--render"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const Result r = run(c.args);
    EXPECT_EQ(r.code, 2) << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << r.output;
  }
  EXPECT_EQ(fileText(session), original);
  EXPECT_FALSE(fs::exists(dir_ / "m.json"));
}

}  // namespace
