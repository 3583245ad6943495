#include "skein/error.h"
#include "skein/io/atomic_file.h"
#include "skein/io/model_export.h"
#include "skein/io/model_json.h"
#include "skein/io/session_replay.h"
#include "skein/io/svg_export.h"
#include "skein/render/image.h"
#include "skein/render/renderer.h"
#include "skein/tools/sketchbook/sketchbook.h"

#include "verbs.h"

#include <algorithm>
#include <cctype>
#include <iostream>
#include <vector>

namespace skein::cli {
namespace {

std::unique_ptr<session::Session> replayAndWarn(const std::filesystem::path& path) {
  std::vector<std::string> warnings;
  auto s = io::replaySessionFile(path, &warnings);
  warnings.insert(warnings.end(), s->warnings().begin(), s->warnings().end());
  for (const std::string& w : warnings) {
    std::cerr << "warning: " << path.string() << ": " << w << '\n';
  }
  return s;
}

std::string pngBytes(const session::Session& s, const std::filesystem::path& out,
                     std::optional<int> w, std::optional<int> h) {
  render::Overlay overlay;
  overlay.hiddenItems = tools::sketchbook::hiddenItems(s.document());  // other pages
  return render::encodePng(
      render::renderToImage(s.document(), io::finalCamera(s, w, h), {}, overlay),
      "PNG " + out.string());
}

void checkSize(std::optional<int> v, const char* name) {
  if (v && (*v <= 0 || *v > 16384)) {
    throw InputError(std::string("--") + name +
                     ": expected a size in pixels from 1 to 16384, found " + std::to_string(*v));
  }
}

// The path as it will be once written, for comparing paths that may be spelled differently.
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path r = std::filesystem::weakly_canonical(p, ec);
  return ec ? std::filesystem::absolute(p).lexically_normal() : r;
}

// An output named as the input, or as another output, would destroy the input or one of the
// results: refused before anything is read or written.
void checkDistinct(const std::filesystem::path& input,
                   const std::vector<std::pair<std::string, std::filesystem::path>>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const auto& [option, path] = outputs[i];
    if (resolved(path) == resolved(input)) {
      throw InputError(option + " " + path.string() +
                       ": expected a file other than the input session, found the input itself");
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (resolved(path) == resolved(outputs[j].second)) {
        throw InputError(option + " " + path.string() + ": expected a file other than " +
                         outputs[j].first + "'s, found the same file");
      }
    }
  }
}

// Writes every output or none: all are staged (written to temporary files) first, then renamed
// into place. If a rename fails, the outputs already renamed by this run are removed again.
void writeAll(const std::vector<std::pair<std::filesystem::path, std::string>>& outputs) {
  std::vector<io::StagedFile> staged;
  staged.reserve(outputs.size());
  for (const auto& [path, bytes] : outputs) {
    staged.emplace_back(path, bytes);
  }
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      staged[i].commit();
    } catch (const Error&) {
      for (std::size_t j = 0; j < i; ++j) {
        std::error_code ec;
        std::filesystem::remove(staged[j].path(), ec);
      }
      throw;
    }
  }
}

// The export format of an output path: from its extension, OBJ when it has none (as before
// there were other formats, e.g. /dev/stdout); an unknown extension is an InputError.
io::ExportFormat formatOf(const std::filesystem::path& path) {
  return path.extension().empty() ? io::ExportFormat::Obj : io::exportFormatOf(path);
}

// The bytes of the model in the format of `path`'s extension; an InputError names the path.
std::string exportedBytes(const session::Session& s, const std::filesystem::path& path,
                          io::ExportFormat format) {
  try {
    return io::exportBytes(s.document(), format);
  } catch (const InputError& e) {
    throw withContext(path.string(), e);
  }
}

}  // namespace

int runReplay(const ReplayArgs& args) {
  std::vector<std::pair<std::string, std::filesystem::path>> names{{"--out", args.out}};
  if (args.exportObj) {
    names.emplace_back("--export", *args.exportObj);
  }
  if (args.renderPng) {
    names.emplace_back("--render", *args.renderPng);
  }
  checkDistinct(args.session, names);
  std::optional<io::ExportFormat> exportFormat;
  if (args.exportObj) {
    exportFormat = formatOf(*args.exportObj);  // a bad extension: before replaying
  }
  const auto s = replayAndWarn(args.session);
  // Everything is computed before anything is written: a failure leaves no partial output.
  std::vector<std::pair<std::filesystem::path, std::string>> outputs;
  outputs.emplace_back(args.out, io::modelToJson(*s).dump(1) + "\n");
  if (args.exportObj) {
    outputs.emplace_back(*args.exportObj, exportedBytes(*s, *args.exportObj, *exportFormat));
  }
  if (args.renderPng) {
    outputs.emplace_back(*args.renderPng,
                         pngBytes(*s, *args.renderPng, std::nullopt, std::nullopt));
  }
  writeAll(outputs);
  std::cout << "replayed " << s->events().size() << " events: " << s->document().curveCount()
            << " curves -> " << args.out.string() << '\n';
  return 0;
}

int runRender(const RenderArgs& args) {
  checkSize(args.width, "width");
  checkSize(args.height, "height");
  checkDistinct(args.session, {{"--out", args.out}});
  const auto s = replayAndWarn(args.session);
  io::writeFileAtomically(args.out, pngBytes(*s, args.out, args.width, args.height));
  std::cout << "rendered " << args.out.string() << '\n';
  return 0;
}

int runExport(const ExportArgs& args) {
  checkDistinct(args.session, {{"--out", args.out}});
  std::string ext = args.out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  const bool svg = args.format == "svg" || (args.format.empty() && ext == ".svg");
  std::optional<io::ExportFormat> format;
  if (!svg) {
    format = args.format.empty() ? formatOf(args.out) : io::parseExportFormat(args.format);
    if (!format) {
      throw InputError("--format: expected obj, ply, glb, step, iges, vtu or svg, found \"" +
                       args.format + "\"");
    }
    if (args.page) {
      throw InputError("--page: a page is exported as SVG only (--format svg or --out FILE.svg)");
    }
  }
  const auto s = replayAndWarn(args.session);
  if (svg) {
    const int page = args.page.value_or(tools::sketchbook::sketchbookOf(s->document()).current);
    try {
      io::writePageSvgFile(s->document(), page, args.out);
    } catch (const InputError& e) {
      throw withContext("--page", e);
    }
    std::cout << "exported page " << page << " to " << args.out.string() << '\n';
    return 0;
  }
  io::writeFileAtomically(args.out, exportedBytes(*s, args.out, *format));
  std::cout << "exported " << args.out.string() << " (" << io::exportFormatName(*format) << ")\n";
  return 0;
}

}  // namespace skein::cli
