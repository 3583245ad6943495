#include "skein/io/model_export.h"

#include "skein/error.h"
#include "skein/io/atomic_file.h"
#include "skein/io/glb_export.h"
#include "skein/io/obj_export.h"
#include "skein/io/ply_export.h"
#include "skein/io/vtu_export.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace skein::io {
namespace {

struct Named {
  const char* name;
  ExportFormat format;
};

// Every name and extension, the canonical name of each format first.
constexpr std::array<Named, 8> kNames{{{"obj", ExportFormat::Obj},
                                       {"ply", ExportFormat::Ply},
                                       {"glb", ExportFormat::Glb},
                                       {"step", ExportFormat::Step},
                                       {"stp", ExportFormat::Step},
                                       {"iges", ExportFormat::Iges},
                                       {"igs", ExportFormat::Iges},
                                       {"vtu", ExportFormat::Vtu}}};

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return out;
}

}  // namespace

std::string exportFormatName(ExportFormat format) {
  for (const Named& n : kNames) {
    if (n.format == format) {
      return n.name;
    }
  }
  return "?";
}

std::optional<ExportFormat> parseExportFormat(std::string_view name) {
  const std::string key = lower(name);
  for (const Named& n : kNames) {
    if (key == n.name) {
      return n.format;
    }
  }
  return std::nullopt;
}

std::vector<std::string> exportExtensions() {
  std::vector<std::string> out;
  out.reserve(kNames.size());
  for (const Named& n : kNames) {
    out.push_back(std::string(".") + n.name);
  }
  return out;
}

ExportFormat exportFormatOf(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (const auto format = parseExportFormat(ext.empty() ? ext : ext.substr(1))) {
    return *format;
  }
  std::string known;
  for (const std::string& e : exportExtensions()) {
    known += (known.empty() ? "" : " ") + e;
  }
  throw InputError(path.string() + ": expected an export file extension (" + known + "), found " +
                   (ext.empty() ? std::string("none") : "\"" + ext + "\""));
}

std::string exportBytes(const document::Document& doc, ExportFormat format,
                        const ExportOptions& options) {
  switch (format) {
    case ExportFormat::Obj:
      return objText(doc);
    case ExportFormat::Ply:
      return plyText(doc);
    case ExportFormat::Glb:
      return glbBytes(doc);
    case ExportFormat::Step:
      return stepBytes(doc, options.cad);
    case ExportFormat::Iges:
      return igesBytes(doc, options.cad);
    case ExportFormat::Vtu:
      return vtuText(doc);
  }
  throw InputError("export: unknown format");
}

void exportModel(const document::Document& doc, const std::filesystem::path& path,
                 const ExportOptions& options) {
  const ExportFormat format = exportFormatOf(path);
  std::string bytes;
  try {
    bytes = exportBytes(doc, format, options);
  } catch (const InputError& e) {
    throw withContext(path.string(), e);
  }
  writeFileAtomically(path, bytes);
}

}  // namespace skein::io
