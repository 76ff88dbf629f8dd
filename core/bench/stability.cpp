// Stability rows: methods, verdicts and the table forms (see stability.h).
#include "core/bench/stability.h"

#include "core/bench/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

namespace specula::bench {
namespace {

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string kib(std::size_t bytes) {
  return format("%.0f", static_cast<double>(bytes) / 1024.0);
}

std::string psnrText(const StabilityRow& row) {
  if (!row.error.empty()) return "-";
  if (!row.psnr) return "n/a";
  return format("%.2f", *row.psnr) + (row.curvedWithoutR ? "p" : "");
}

// "96/96 env 432/384+48 gloss 0/0" in KiB, allocated/planned (env: the maps + the face bound).
std::string memoryText(const StabilityRow& row) {
  if (!row.error.empty()) return "-";
  std::string text = kib(row.mapBytes) + "/" + kib(row.mapPlanBytes);
  if (row.envBytes > 0 || row.envPlanBytes > 0)
    text += " env " + kib(row.envBytes) + "/" + kib(row.envPlanBytes) + "+" +
            kib(row.envFacePlanBytes);
  if (row.glossBytes > 0 || row.glossPlanBytes > 0)
    text += " gloss " + kib(row.glossBytes) + "/" + kib(row.glossPlanBytes);
  if (row.traceBytes > 0 || row.tracePlanBytes > 0)
    text += " trace " + kib(row.traceBytes) + "/" + kib(row.tracePlanBytes);
  return text;
}

// A verdict's reason about memory off the plan (judgeRow's wording), for "memory as planned".
bool isMemoryReason(const std::string& reason) {
  for (const char* prefix : {"maps ", "env maps ", "gloss ", "trace buffers "})
    if (reason.rfind(prefix, 0) == 0) return true;
  return false;
}

std::string padded(std::string text, std::size_t width) {
  if (text.size() < width) text.append(width - text.size(), ' ');
  return text;
}

}  // namespace

bool StabilityMethod::rendersCurved() const {
  return method != ReflectionMethod::Stencil && curved != CurvedMethod::None;
}

int StabilityMethod::warmupFrames(int depth) const {
  return curved == CurvedMethod::ViewIndependent ? std::max(1, depth) : 1;
}

const std::vector<StabilityMethod>& stabilityMethods() {
  using R = ReflectionMethod;
  using C = CurvedMethod;
  static const std::vector<StabilityMethod> methods = {
      {"reflection-tracing", R::ReflectionTracing, C::None, EnvMap::Cube},
      {"stencil", R::Stencil, C::None, EnvMap::Cube},
      {"traditional", R::Traditional, C::None, EnvMap::Cube},
      {"view-dependent", R::ReflectionTracing, C::ViewDependent, EnvMap::Cube},
      {"view-independent-cube", R::ReflectionTracing, C::ViewIndependent, EnvMap::Cube},
      {"view-independent-paraboloid", R::ReflectionTracing, C::ViewIndependent, EnvMap::Paraboloid},
      {"traced", R::ReflectionTracing, C::Traced, EnvMap::Cube},
      // The traditional method traces curved reflectors too (the stencil method cannot); its
      // views draw traced reflectors through the same path (drawPlainObjects).
      {"traditional-view-dependent", R::Traditional, C::ViewDependent, EnvMap::Cube},
      {"traditional-view-independent-cube", R::Traditional, C::ViewIndependent, EnvMap::Cube},
      {"traditional-view-independent-paraboloid", R::Traditional, C::ViewIndependent,
       EnvMap::Paraboloid},
      {"traditional-traced", R::Traditional, C::Traced, EnvMap::Cube},
  };
  return methods;
}

std::string stabilityMethodNames() {
  std::string names;
  for (const StabilityMethod& m : stabilityMethods())
    names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

Scene withoutCurvedReflections(const Scene& scene) {
  Scene copy = scene;
  for (Object& o : copy.objects)
    if (o.reflector == ReflectorClass::Curved) o.tint = glm::vec3(0.0f);
  return copy;
}

const char* toString(RowStatus status) {
  switch (status) {
    case RowStatus::Clean: return "clean";
    case RowStatus::Warning: return "warning";
    case RowStatus::Failure: return "FAIL";
  }
  return "?";
}

std::string RowVerdict::text() const {
  if (reasons.empty()) return "clean";
  std::string out;
  for (const std::string& r : reasons) out += (out.empty() ? "" : "; ") + r;
  return out;
}

RowVerdict judgeRow(const StabilityRow& row, double psnrFloor) {
  RowVerdict v;
  const auto fail = [&](std::string reason) {
    v.status = RowStatus::Failure;
    v.reasons.push_back(std::move(reason));
  };
  const auto warn = [&](std::string reason) {
    if (v.status == RowStatus::Clean) v.status = RowStatus::Warning;
    v.reasons.push_back(std::move(reason));
  };
  if (!row.error.empty()) fail("draw failed: " + row.error);
  if (row.nonFinitePixels > 0) fail(std::to_string(row.nonFinitePixels) + " NaN/Inf pixels");
  else if (row.nonFiniteFrames > 0) fail(std::to_string(row.nonFiniteFrames) + " frames with NaN/Inf");
  if (row.glErrors > 0) fail(std::to_string(row.glErrors) + " GL errors");
  if (!row.error.empty()) return v;
  if (row.mapBytes != row.mapPlanBytes)
    warn("maps " + kib(row.mapBytes) + " KiB, planned " + kib(row.mapPlanBytes) + " KiB");
  if (row.envBytes < row.envPlanBytes || (row.envPlanBytes == 0 && row.envBytes > 0))
    warn("env maps " + kib(row.envBytes) + " KiB, planned " + kib(row.envPlanBytes) + " KiB");
  else if (row.envBytes > row.envPlanBytes + row.envFacePlanBytes)
    warn("env maps " + kib(row.envBytes) + " KiB, planned at most " +
         kib(row.envPlanBytes + row.envFacePlanBytes) + " KiB");
  if (row.glossBytes > row.glossPlanBytes)
    warn("gloss " + kib(row.glossBytes) + " KiB, planned " + kib(row.glossPlanBytes) + " KiB");
  if (row.traceBytes > row.tracePlanBytes || (row.tracePlanBytes > 0 && row.traceBytes == 0))
    warn("trace buffers " + kib(row.traceBytes) + " KiB, planned " + kib(row.tracePlanBytes) +
         " KiB");
  if (row.psnr && !(*row.psnr >= psnrFloor))
    warn("PSNR " + format("%.1f", *row.psnr) + " < " + format("%.0f", psnrFloor) + " dB");
  return v;
}

bool anyFailure(const std::vector<StabilityRow>& rows, double psnrFloor) {
  return std::any_of(rows.begin(), rows.end(), [&](const StabilityRow& r) {
    return judgeRow(r, psnrFloor).status == RowStatus::Failure;
  });
}

std::string formatStabilityText(const std::vector<StabilityRow>& rows, double psnrFloor) {
  std::vector<std::vector<std::string>> cells = {
      {"scene", "method", "depth", "levels", "nan/inf", "gl err", "psnr dB",
       "maps KiB alloc/plan", "ms", "status"}};
  int counts[3] = {0, 0, 0};
  for (const StabilityRow& r : rows) {
    const RowVerdict v = judgeRow(r, psnrFloor);
    ++counts[static_cast<int>(v.status)];
    cells.push_back({r.scene, r.method, std::to_string(r.depth), std::to_string(r.levels),
                     std::to_string(r.nonFinitePixels), std::to_string(r.glErrors), psnrText(r),
                     memoryText(r), r.error.empty() ? format("%.2f", r.medianMs) : "-", v.text()});
  }
  std::vector<std::size_t> widths(cells[0].size(), 0);
  for (const auto& line : cells)
    for (std::size_t c = 0; c < line.size(); ++c) widths[c] = std::max(widths[c], line[c].size());
  std::string out;
  for (const auto& line : cells) {
    std::string text;
    for (std::size_t c = 0; c < line.size(); ++c)
      text += c + 1 < line.size() ? padded(line[c], widths[c] + 2) : line[c];
    out += text + "\n";
  }
  out += std::to_string(rows.size()) + " rows: " + std::to_string(counts[0]) + " clean, " +
         std::to_string(counts[1]) + " warnings, " + std::to_string(counts[2]) + " failures\n";
  return out;
}

std::string formatStabilityCsv(const std::vector<StabilityRow>& rows, double psnrFloor) {
  std::string out =
      "scene,method,depth,width,height,frames,nonFinitePixels,nonFiniteFrames,glErrors,psnr,"
      "reflectivePixels,curvedWithoutR,reflections,levels,mapBytes,mapPlanBytes,envBytes,"
      "envPlanBytes,envFacePlanBytes,glossBytes,glossPlanBytes,traceBytes,tracePlanBytes,medianMs,status,reasons,error\n";
  for (const StabilityRow& r : rows) {
    const RowVerdict v = judgeRow(r, psnrFloor);
    const std::string psnr = r.psnr ? format("%.4f", *r.psnr) : "";
    out += csvField(r.scene) + "," + csvField(r.method) + "," + std::to_string(r.depth) + "," +
           std::to_string(r.width) + "," + std::to_string(r.height) + "," +
           std::to_string(r.frames) + "," + std::to_string(r.nonFinitePixels) + "," +
           std::to_string(r.nonFiniteFrames) + "," + std::to_string(r.glErrors) + "," + psnr +
           "," + std::to_string(r.reflectivePixels) + "," + (r.curvedWithoutR ? "1" : "0") +
           "," + std::to_string(r.reflections) + "," + std::to_string(r.levels) + "," +
           std::to_string(r.mapBytes) + "," + std::to_string(r.mapPlanBytes) + "," +
           std::to_string(r.envBytes) + "," + std::to_string(r.envPlanBytes) + "," +
           std::to_string(r.envFacePlanBytes) + "," + std::to_string(r.glossBytes) + "," +
           std::to_string(r.glossPlanBytes) + "," + std::to_string(r.traceBytes) + "," +
           std::to_string(r.tracePlanBytes) + "," + format("%.3f", r.medianMs) + "," +
           toString(v.status) + "," + csvField(v.reasons.empty() ? "" : v.text()) + "," +
           csvField(r.error) + "\n";
  }
  return out;
}

std::string formatStabilityJson(const std::vector<StabilityRow>& rows, double psnrFloor,
                                const std::string& note) {
  nlohmann::json list = nlohmann::json::array();
  for (const StabilityRow& r : rows) {
    const RowVerdict v = judgeRow(r, psnrFloor);
    list.push_back({{"scene", r.scene},
                    {"method", r.method},
                    {"depth", r.depth},
                    {"width", r.width},
                    {"height", r.height},
                    {"frames", r.frames},
                    {"error", r.error},
                    {"nonFinitePixels", r.nonFinitePixels},
                    {"nonFiniteFrames", r.nonFiniteFrames},
                    {"glErrors", r.glErrors},
                    {"psnr", r.psnr ? nlohmann::json(*r.psnr) : nlohmann::json(nullptr)},
                    {"reflectivePixels", r.reflectivePixels},
                    {"curvedWithoutR", r.curvedWithoutR},
                    {"reflections", r.reflections},
                    {"levels", r.levels},
                    {"mapBytes", r.mapBytes},
                    {"mapPlanBytes", r.mapPlanBytes},
                    {"envBytes", r.envBytes},
                    {"envPlanBytes", r.envPlanBytes},
                    {"envFacePlanBytes", r.envFacePlanBytes},
                    {"glossBytes", r.glossBytes},
                    {"glossPlanBytes", r.glossPlanBytes},
                    {"traceBytes", r.traceBytes},
                    {"tracePlanBytes", r.tracePlanBytes},
                    {"medianMs", r.medianMs},
                    {"status", toString(v.status)},
                    {"reasons", v.reasons}});
  }
  const nlohmann::json doc = {{"note", note}, {"psnrFloor", psnrFloor}, {"rows", list}};
  return doc.dump(2) + "\n";
}

std::string formatStabilityMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor) {
  std::string out =
      "| scene | method | depth | levels | NaN/Inf px | GL errors | PSNR dB | maps KiB alloc/plan | "
      "frame ms | status |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StabilityRow& r : rows) {
    const RowVerdict v = judgeRow(r, psnrFloor);
    out += "| " + r.scene + " | " + r.method + " | " + std::to_string(r.depth) + " | " +
           std::to_string(r.levels) + " | " +
           std::to_string(r.nonFinitePixels) + " | " + std::to_string(r.glErrors) + " | " +
           psnrText(r) + " | " + memoryText(r) + " | " +
           (r.error.empty() ? format("%.2f", r.medianMs) : "-") + " | " +
           (v.status == RowStatus::Clean ? std::string("clean")
                                         : std::string(toString(v.status)) + ": " + v.text()) +
           " |\n";
  }
  return out;
}

std::string formatStabilitySummaryMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor) {
  struct Group {
    std::string scene, method;
    std::string depths, levels, psnr, ms;
    long long nonFinite = 0;
    unsigned long long glErrors = 0;
    bool memoryAsPlanned = true;
    RowStatus status = RowStatus::Clean;
    std::vector<std::string> reasons;
  };
  std::vector<Group> groups;
  for (const StabilityRow& r : rows) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) {
      return g.scene == r.scene && g.method == r.method;
    });
    if (it == groups.end()) {
      groups.push_back({r.scene, r.method, "", "", "", "", 0, 0, true, RowStatus::Clean, {}});
      it = groups.end() - 1;
    }
    const RowVerdict v = judgeRow(r, psnrFloor);
    const auto add = [](std::string& list, const std::string& item) {
      list += (list.empty() ? "" : " / ") + item;
    };
    add(it->depths, std::to_string(r.depth));
    add(it->levels, r.error.empty() ? std::to_string(r.levels) : "-");
    add(it->psnr, psnrText(r));
    add(it->ms, r.error.empty() ? format("%.1f", r.medianMs) : "-");
    it->nonFinite += r.nonFinitePixels + (r.nonFinitePixels == 0 && r.nonFiniteFrames > 0 ? 1 : 0);
    it->glErrors += r.glErrors;
    for (const std::string& reason : v.reasons)
      if (isMemoryReason(reason)) it->memoryAsPlanned = false;
    it->status = std::max(it->status, v.status);
    for (std::string reason : v.reasons) {
      // PSNR reasons differ per depth; one "PSNR < floor" per group is enough.
      if (reason.rfind("PSNR ", 0) == 0) reason = "PSNR < " + format("%.0f", psnrFloor) + " dB";
      if (std::find(it->reasons.begin(), it->reasons.end(), reason) == it->reasons.end())
        it->reasons.push_back(reason);
    }
  }
  std::string out =
      "| scene | method | depths | levels | NaN/Inf px | GL errors | PSNR dB | memory as planned | "
      "frame ms | status |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups) {
    std::string status = toString(g.status);
    if (!g.reasons.empty()) {
      status += ":";
      for (std::size_t i = 0; i < g.reasons.size(); ++i) status += (i ? "; " : " ") + g.reasons[i];
    }
    out += "| " + g.scene + " | " + g.method + " | " + g.depths + " | " + g.levels + " | " +
           std::to_string(g.nonFinite) + " | " + std::to_string(g.glErrors) + " | " + g.psnr +
           " | " + (g.memoryAsPlanned ? "yes" : "no") + " | " + g.ms + " | " + status + " |\n";
  }
  return out;
}

std::string formatStabilitySceneMarkdown(const std::vector<StabilityRow>& rows, double psnrFloor) {
  struct Range {
    double lo = 0.0, hi = 0.0;
    bool any = false;
    void add(double v) {
      lo = any ? std::min(lo, v) : v;
      hi = any ? std::max(hi, v) : v;
      any = true;
    }
    std::string text() const {
      if (!any) return "n/a";
      return lo == hi ? format("%.2f", lo) : format("%.2f", lo) + " - " + format("%.2f", hi);
    }
  };
  struct Group {
    std::string scene;
    int rows = 0;
    long long nonFinite = 0;
    unsigned long long glErrors = 0;
    Range withoutCurved, withCurved;
    bool memoryAsPlanned = true;
    double slowest = 0.0;
    int counts[3] = {0, 0, 0};
  };
  std::vector<Group> groups;
  for (const StabilityRow& r : rows) {
    auto it = std::find_if(groups.begin(), groups.end(), [&](const Group& g) { return g.scene == r.scene; });
    if (it == groups.end()) {
      groups.push_back({});
      it = groups.end() - 1;
      it->scene = r.scene;
    }
    const RowVerdict v = judgeRow(r, psnrFloor);
    ++it->rows;
    ++it->counts[static_cast<int>(v.status)];
    it->nonFinite += r.nonFinitePixels;
    it->glErrors += r.glErrors;
    if (r.psnr) (r.curvedWithoutR ? it->withoutCurved : it->withCurved).add(*r.psnr);
    for (const std::string& reason : v.reasons)
      if (isMemoryReason(reason)) it->memoryAsPlanned = false;
    it->slowest = std::max(it->slowest, r.medianMs);
  }
  std::string out =
      "| scene | rows | NaN/Inf px | GL errors | PSNR dB, curved R = 0 (p) | PSNR dB, the others | "
      "memory as planned | slowest frame ms | clean / warning / FAIL |\n"
      "|---|---|---|---|---|---|---|---|---|\n";
  for (const Group& g : groups) {
    out += "| " + g.scene + " | " + std::to_string(g.rows) + " | " + std::to_string(g.nonFinite) +
           " | " + std::to_string(g.glErrors) + " | " + g.withoutCurved.text() + " | " +
           g.withCurved.text() + " | " + (g.memoryAsPlanned ? "yes" : "no") + " | " +
           format("%.1f", g.slowest) + " | " + std::to_string(g.counts[0]) + " / " +
           std::to_string(g.counts[1]) + " / " + std::to_string(g.counts[2]) + " |\n";
  }
  return out;
}

}  // namespace specula::bench
