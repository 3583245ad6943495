// The skein executable: `skein [FILE]` opens the desktop app, `skein <verb> ...` runs a headless
// verb. The only translation unit that includes CLI11.
#include "skein/error.h"

#include "verbs.h"

#include "bench/bench_runner.h"
#include "bench/ratio_gate.h"
#include "bench/skippy_bench.h"
#ifdef SKEIN_HAS_APP
#include "app/app.h"
#endif

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage =
    "Skein: sketch 3D curves, shells and solids over 3D geometry.\n\n"
    "Usage:\n"
    "  skein [FILE]                 open the desktop app (FILE: a session .json or a mesh)\n"
    "  skein replay SESSION --out MODEL.json [--export FILE] [--render FILE.png]\n"
    "  skein render SESSION --out FILE.png [--width W --height H]\n"
    "  skein export SESSION --out FILE.{obj,ply,glb,step,stp,iges,igs,vtu}\n"
    "  skein export SESSION --out PAGE.svg [--page N]\n"
    "  skein bench [rays|strokes|skippy|gate|all] [--meshes DIR] [--quick] [--json FILE] [--scene "
    "NAME]\n"
    "              [--baseline FILE] [--write-baseline] [--only PREFIX]\n\n"
    "Each verb takes --help. Exit codes: 0 ok, 1 failure, 2 bad input.\n";

// Parses a verb's arguments; returns an exit code when parsing ended the run (help, error).
std::optional<int> parse(CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help
      return app.exit(e);
    }
    std::cerr << "skein " << app.get_name() << ": error: " << e.what() << "\n"
              << "Run 'skein " << app.get_name() << " --help' for usage.\n";
    return 2;
  }
  return std::nullopt;
}

int replayVerb(const std::vector<std::string>& args) {
  CLI::App app("Replay a session file and write the resulting model.", "replay");
  skein::cli::ReplayArgs a;
  app.add_option("SESSION", a.session, "session file (.json)")->required();
  app.add_option("--out", a.out, "model JSON to write")->required();
  app.add_option("--export", a.exportObj,
                 "also export the model (.obj .ply .glb .step .stp .iges .igs .vtu: format from "
                 "the extension)");
  app.add_option("--render", a.renderPng, "also render the final view to PNG");
  if (auto code = parse(app, args)) {
    return *code;
  }
  return skein::cli::runReplay(a);
}

int renderVerb(const std::vector<std::string>& args) {
  CLI::App app("Render a session's final document from its last camera to PNG (headless).",
               "render");
  skein::cli::RenderArgs a;
  app.add_option("SESSION", a.session, "session file (.json)")->required();
  app.add_option("--out", a.out, "PNG file to write")->required();
  app.add_option("--width", a.width, "image width in pixels (default: the camera's viewport)");
  app.add_option("--height", a.height, "image height in pixels (default: the camera's viewport)");
  if (auto code = parse(app, args)) {
    return *code;
  }
  return skein::cli::runRender(a);
}

int exportVerb(const std::vector<std::string>& args) {
  CLI::App app(
      "Export a session's model (OBJ, PLY, binary glTF, STEP, IGES, or its hexahedra as VTK "
      "VTU), or a sketchbook page's curves as SVG. The format comes from the extension of --out.",
      "export");
  skein::cli::ExportArgs a;
  app.add_option("SESSION", a.session, "session file (.json)")->required();
  app.add_option("--out", a.out, "file to write (.obj .ply .glb .step .stp .iges .igs .vtu .svg)")
      ->required();
  app.add_option("--format", a.format,
                 "obj, ply, glb, step, iges, vtu or svg (default: from the extension of --out)")
      ->check(CLI::IsMember({"obj", "ply", "glb", "step", "stp", "iges", "igs", "vtu", "svg"}));
  app.add_option("--page", a.page, "SVG: the sketchbook page to export (default: the current one)");
  if (auto code = parse(app, args)) {
    return *code;
  }
  return skein::cli::runExport(a);
}

int benchVerb(const std::vector<std::string>& args) {
  CLI::App app("Benchmark mesh import, BVH build and ray queries against bare Embree.", "bench");
  skein::bench::BenchOptions o;
  std::string suite = "all";
  app.add_option("SUITE", suite,
                 "rays (import, BVH, ray queries, frames, input-to-ink latency), strokes (every "
                 "engine's stroke on each mesh), skippy (Skippy's Table 1), gate (the ratios "
                 "checked against bench/baseline.json) or all (default: the four)")
      ->check(CLI::IsMember({"rays", "strokes", "skippy", "gate", "all"}));
  app.add_option(
      "--meshes", o.meshDir,
      "folder with the benchmark meshes (fetched there by scripts/fetch_bench_meshes.sh)");
  app.add_flag("--quick", o.quick, "fewer rays and repetitions (a smoke run)");
  app.add_option("--json", o.jsonOut, "also write Google Benchmark's JSON report to this file");
  std::string scene;
  app.add_option("--scene", scene, "skippy: only this scene of Table 1 (e.g. Tree)");
  skein::bench::GateOptions g;
  app.add_option("--baseline", g.baseline,
                 "gate: the baseline ratios to check (default bench/baseline.json)");
  app.add_flag("--write-baseline", g.write,
               "gate: measure the ratios and write them to the baseline instead of checking");
  app.add_option("--only", g.only,
                 "gate, strokes: only the ratios or edits whose names start with this");
  if (auto code = parse(app, args)) {
    return *code;
  }
  o.only = g.only;
  int rc = 0;
  if (suite == "rays" || suite == "all") {
    rc = skein::bench::runBenchmarks(o);
  }
  if (suite == "strokes" || suite == "all") {
    rc = std::max(rc, skein::bench::runStrokeBenchmarks(o));
  }
  if (suite == "skippy" || suite == "all") {
    skein::bench::SkippyBenchOptions so;
    so.meshDir = o.meshDir;
    so.quick = o.quick;
    so.scene = scene;
    // `skein bench` (all) skips Skippy's scenes when they were never fetched.
    so.skipWhenMissing = suite == "all";
    if (o.jsonOut) {
      so.jsonOut = suite == "skippy" ? *o.jsonOut
                                     : std::filesystem::path(o.jsonOut->string() + ".skippy.json");
    }
    rc = std::max(rc, skein::bench::runSkippyBench(so));
  }
  if (suite == "gate" || suite == "all") {
    g.quick = o.quick;
    rc = std::max(rc, skein::bench::runRatioGate(g));
  }
  return rc;
}

int appMode(const std::vector<std::string>& args) {
  CLI::App app("Open the Skein desktop app.", "skein");
  app.footer(kUsage);
#ifdef SKEIN_HAS_APP
  skein::app::AppOptions o;
  app.add_option("FILE", o.file, "a session (.json) or a mesh (.obj .ply .stl .off .gltf .glb)");
  app.add_option("--input-script", o.inputScript,
                 "replay synthetic mouse/keyboard input from a JSON file (for tests and demos)");
  app.add_option("--screenshot", o.screenshot, "save the last frame to this PNG before exiting");
  app.add_option("--frames", o.maxFrames, "exit after this many frames (0: run until closed)");
  app.add_option("--journal", o.journal, "journal file (default: beside the document)");
  app.add_option("--frame-delay-ms", o.frameDelayMs,
                 "add this many milliseconds to every frame: a slow machine on purpose, to test "
                 "that input stays true at any frame rate")
      ->check(CLI::Range(0, 10'000));
  const std::map<std::string, skein::app::UnsavedOnQuit> onQuit{
      {"ask", skein::app::UnsavedOnQuit::Ask},
      {"save", skein::app::UnsavedOnQuit::Save},
      {"discard", skein::app::UnsavedOnQuit::Discard},
      {"keep", skein::app::UnsavedOnQuit::Keep}};
  app.add_option("--on-quit", o.unsavedOnQuit,
                 "closing with unsaved changes: ask, save, discard (the journal becomes a "
                 "backup) or keep (the journal stays, to recover); default: ask, or keep under "
                 "--input-script")
      ->transform(CLI::CheckedTransformer(onQuit, CLI::ignore_case));
  const std::map<std::string, skein::app::RecoveryChoice> recovery{
      {"recover", skein::app::RecoveryChoice::Recover},
      {"keep", skein::app::RecoveryChoice::KeepAsBackup},
      {"discard", skein::app::RecoveryChoice::Discard}};
  app.add_option("--recovery", o.recovery,
                 "unsaved work from a crash: recover, keep (as a backup) or discard (to the "
                 "backup); default: ask")
      ->transform(CLI::CheckedTransformer(recovery, CLI::ignore_case));
  if (auto code = parse(app, args)) {
    return *code;
  }
  return skein::app::runApp(o);
#else
  if (auto code = parse(app, args)) {
    return *code;
  }
  std::cerr << "skein: this build has no desktop app (configured with SKEIN_BUILD_APP=OFF)\n"
            << kUsage;
  return 1;
#endif
}

int dispatch(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!args.empty()) {
    const std::string verb = args.front();
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    if (verb == "replay") {
      return replayVerb(rest);
    }
    if (verb == "render") {
      return renderVerb(rest);
    }
    if (verb == "export") {
      return exportVerb(rest);
    }
    if (verb == "bench") {
      return benchVerb(rest);
    }
    if (verb == "help") {
      std::cout << kUsage;
      return 0;
    }
  }
  return appMode(args);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(argc, argv);
  } catch (const skein::InputError& e) {
    std::cerr << "skein: error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "skein: failure: " << e.what() << '\n';
    return 1;
  } catch (...) {
    std::cerr << "skein: failure: unknown exception\n";
    return 1;
  }
}
