// Benchmark rows: Pareto front, CSV, JSON and markdown (see results.h).
#include "core/bench/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

namespace specula::bench {

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

namespace {

std::string number(double value, const char* format = "%.4g") {
  if (!std::isfinite(value)) return value > 0 ? "inf" : (value < 0 ? "-inf" : "nan");
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(at));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (at - static_cast<double>(lo));
}

const char* kindName(RowKind kind) {
  switch (kind) {
    case RowKind::Renderer: return "renderer";
    case RowKind::Reference: return "reference";
    case RowKind::Plain: return "plain";
  }
  return "renderer";
}

// "3.42", or "-" where there is no ratio.
std::string ratioText(double ratio) { return std::isfinite(ratio) ? number(ratio, "%.2f") : "-"; }

double megabytes(double bytes) { return bytes / (1024.0 * 1024.0); }

}  // namespace

Spread spreadOf(std::vector<double> samples) {
  Spread s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  s.median = quantile(samples, 0.5);
  s.min = samples.front();
  s.max = samples.back();
  s.q1 = quantile(samples, 0.25);
  s.q3 = quantile(samples, 0.75);
  return s;
}

std::vector<bool> paretoFront(const std::vector<double>& times, const std::vector<double>& psnrs) {
  const std::size_t n = std::min(times.size(), psnrs.size());
  std::vector<bool> front(n, false);
  const auto finite = [&](std::size_t i) { return std::isfinite(times[i]) && std::isfinite(psnrs[i]); };
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(i)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < n && !dominated; ++j) {
      if (j == i || !finite(j)) continue;
      dominated = times[j] <= times[i] && psnrs[j] >= psnrs[i] &&
                  (times[j] < times[i] || psnrs[j] > psnrs[i]);
    }
    front[i] = !dominated;
  }
  return front;
}

void markPareto(std::vector<BenchRow>& rows) {
  std::map<std::string, std::vector<std::size_t>> byScene;
  for (std::size_t i = 0; i < rows.size(); ++i) byScene[rows[i].scene].push_back(i);
  for (const auto& [scene, indices] : byScene) {
    std::vector<double> times, psnrs;
    for (std::size_t i : indices) {
      // The plain pass is the floor and the tracer the goal, neither a configuration: a
      // non-finite point is out of the front. With the tracer in, a tracer faster than every
      // configuration would be the whole front and say nothing about the configurations.
      const bool outside = rows[i].kind != RowKind::Renderer;
      times.push_back(outside ? NAN : rows[i].cpuMs.median);
      psnrs.push_back(rows[i].psnr);
    }
    const std::vector<bool> front = paretoFront(times, psnrs);
    for (std::size_t k = 0; k < indices.size(); ++k) rows[indices[k]].pareto = front[k];
  }
}

std::string configText(const BenchRow& row) {
  std::string text = row.config;
  if (!row.sameAs.empty()) text += " (same as " + row.sameAs + ")";
  if (row.curvedR0) text += " (PSNR against curved R = 0)";
  return text;
}

const BenchRow* plainRowFor(const std::vector<BenchRow>& rows, const BenchRow& row) {
  for (const BenchRow& r : rows)
    if (r.kind == RowKind::Plain && r.scene == row.scene && r.width == row.width &&
        r.height == row.height)
      return &r;
  return nullptr;
}

void setPlainRatios(std::vector<BenchRow>& rows) {
  std::vector<double> ratios(rows.size(), NAN);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const BenchRow* plain = plainRowFor(rows, rows[i]);
    if (!plain || !std::isfinite(plain->cpuMs.median) || plain->cpuMs.median <= 0.0) continue;
    ratios[i] = plain == &rows[i] ? 1.0 : rows[i].cpuMs.median / plain->cpuMs.median;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i].plainRatio = ratios[i];
}

std::string formatCsv(const std::vector<BenchRow>& rows) {
  std::string csv =
      "kind,scene,config,method,curved,culling,width,height,depth,frames,"
      "cpu_ms_median,cpu_ms_min,cpu_ms_max,cpu_ms_q1,cpu_ms_q3,"
      "gpu_ms_median,gpu_ms_min,gpu_ms_max,reflections,cube_faces,texels,texture_bytes,"
      "traditional_bytes,psnr_db,rmse,reflective_pixels,pareto,reflected_samples,"
      "texel_efficiency,x_plain,psnr_curved_db,curved_pixels,same_as,curved_r0\n";
  for (const BenchRow& r : rows) {
    const std::vector<std::string> fields = {
        kindName(r.kind), r.scene, r.config, r.method, r.curved, r.culling ? "on" : "off",
        std::to_string(r.width), std::to_string(r.height), std::to_string(r.depth),
        std::to_string(r.frames), number(r.cpuMs.median), number(r.cpuMs.min),
        number(r.cpuMs.max), number(r.cpuMs.q1), number(r.cpuMs.q3), number(r.gpuMs.median),
        number(r.gpuMs.min), number(r.gpuMs.max), std::to_string(r.reflections),
        std::to_string(r.cubeFaces), std::to_string(r.texels), number(r.textureBytes, "%.0f"),
        number(r.traditionalBytes, "%.0f"), number(r.psnr), number(r.rmse, "%.5g"),
        std::to_string(r.reflectivePixels), r.pareto ? "1" : "0",
        std::to_string(r.reflectedSamples), number(r.texelEfficiency, "%.3f"),
        std::isfinite(r.plainRatio) ? number(r.plainRatio, "%.4g") : std::string(),
        std::isfinite(r.curvedPsnr) ? number(r.curvedPsnr) : std::string(),
        std::to_string(r.curvedPixels), r.sameAs, r.curvedR0 ? "1" : "0"};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (i > 0) csv += ',';
      csv += csvField(fields[i]);
    }
    csv += '\n';
  }
  return csv;
}

std::string formatJson(const std::vector<BenchRow>& rows, const std::string& note,
                       const std::string& gl) {
  using nlohmann::json;
  // JSON has no infinity: non-finite numbers are written as null.
  const auto num = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  const auto spread = [&](const Spread& s) {
    return json{{"median", num(s.median)}, {"min", num(s.min)}, {"max", num(s.max)},
                {"q1", num(s.q1)}, {"q3", num(s.q3)}};
  };
  json list = json::array();
  for (const BenchRow& r : rows) {
    json settings = json::object();
    for (const auto& [key, value] : r.combination) settings[key] = value;
    list.push_back({{"kind", kindName(r.kind)}, {"scene", r.scene}, {"config", r.config},
                    {"sweep", settings}, {"method", r.method}, {"curved", r.curved},
                    {"culling", r.culling}, {"width", r.width}, {"height", r.height},
                    {"depth", r.depth}, {"frames", r.frames}, {"cpuMs", spread(r.cpuMs)},
                    {"gpuMs", spread(r.gpuMs)}, {"reflections", r.reflections},
                    {"cubeFaces", r.cubeFaces}, {"texels", r.texels},
                    {"textureBytes", num(r.textureBytes)},
                    {"traditionalBytes", num(r.traditionalBytes)}, {"psnr", num(r.psnr)},
                    {"rmse", num(r.rmse)}, {"reflectivePixels", r.reflectivePixels},
                    {"pareto", r.pareto}, {"reflectedSamples", r.reflectedSamples},
                    {"texelEfficiency", num(r.texelEfficiency)}, {"xPlain", num(r.plainRatio)},
                    {"psnrCurved", num(r.curvedPsnr)}, {"curvedPixels", r.curvedPixels},
                    {"sameAs", r.sameAs.empty() ? json(nullptr) : json(r.sameAs)},
                    {"curvedR0", r.curvedR0}});
  }
  json root{{"format", "specula-bench"}, {"version", 3}, {"note", note}};
  if (!gl.empty()) root["gl"] = gl;
  root["rows"] = list;
  return root.dump(2) + "\n";
}

const std::vector<PaperFigures>& paperTable1() {
  static const std::vector<PaperFigures> kTable = {
      {"paper_a", 2, 38, 19, 0.5, 1.8, 62, 26, 6, 10, 21, 0.9, 1.9},
      {"paper_b", 2, 16, 32, 0.5, 1.0, 19, 1, 18, 17, 97, 1.6, 1.4},
      {"paper_c", 2, 16, 29, 0.5, 1.0, 28, 4, 12, 8, 44, 1.3, 1.3},
      {"paper_d", 3, 46, 13, 0.8, 1.0, 69, 15, 6, 7, 27, 1.1, 1.1},
  };
  return kTable;
}

std::string formatPaperTable(const std::vector<BenchRow>& rows) {
  std::string table =
      "| scene | config | method | culling | reflections (paper) | fps (paper) | memory MB (paper) | "
      "traditional's memory MB (paper) | PSNR dB |\n|---|---|---|---|---|---|---|---|---|\n";
  bool any = false;
  for (const PaperFigures& paper : paperTable1()) {
    for (const BenchRow& r : rows) {
      if (r.kind != RowKind::Renderer || r.scene != paper.scene || r.depth != paper.depth) continue;
      const bool traditional = r.method == "traditional";
      const bool tracing = r.method == "reflection-tracing";
      const bool vd = r.curved == "view-dependent";
      const bool vi = r.curved == "view-independent";
      if (!(tracing && (vd || vi)) && !(traditional && vd)) continue;
      const double fps = r.cpuMs.median > 0 ? 1000.0 / r.cpuMs.median : 0.0;
      std::string reflections, paperFps, paperMem, paperTrad;
      if (vi && tracing) {
        reflections = std::to_string(r.reflections) + " + " + std::to_string(r.cubeFaces) +
                      " faces (" + std::to_string(paper.viPlanarDynamic) + " dyn / " +
                      std::to_string(paper.viPlanarStatic) + " static + " +
                      std::to_string(paper.viCurved) + ")";
        paperFps = number(fps, "%.1f") + " (" + number(paper.viFpsStatic, "%.0f") + " static)";
        paperMem = number(megabytes(r.textureBytes), "%.2f") + " (" + number(paper.viMemoryMB, "%.1f") + ")";
        paperTrad = number(megabytes(r.traditionalBytes), "%.2f") + " (" +
                    number(paper.viTraditionalMB, "%.1f") + ")";
      } else {
        reflections = std::to_string(r.reflections) + " (" + std::to_string(paper.vdReflections) + ")";
        paperFps = number(fps, "%.1f") + (traditional ? " (-)" : " (" + number(paper.vdFps, "%.0f") + ")");
        paperMem = number(megabytes(r.textureBytes), "%.2f") +
                   (traditional ? " (" + number(paper.vdTraditionalMB, "%.1f") + ")"
                                : " (" + number(paper.vdMemoryMB, "%.1f") + ")");
        paperTrad = number(megabytes(r.traditionalBytes), "%.2f") + " (" +
                    number(paper.vdTraditionalMB, "%.1f") + ")";
      }
      const std::string method = traditional ? "traditional" : (vd ? "view-dependent" : "view-independent");
      // The config column tells rows apart that share method and culling but differ in a
      // swept key (distance correction, map size, ...).
      table += "| " + r.scene + " | " + configText(r) + " | " + method + " | " + (r.culling ? "on" : "off") + " | " +
               reflections + " | " + paperFps + " | " + paperMem + " | " + paperTrad + " | " +
               number(r.psnr, "%.2f") + " |\n";
      any = true;
    }
  }
  return any ? table : std::string();
}

std::string formatMarkdownRows(const std::vector<BenchRow>& rows) {
  std::string table =
      "| scene | config | frame ms median [min, max] | x plain | gpu ms | reflections | texels | "
      "memory MB | PSNR dB | curved PSNR dB | RMSE | Pareto | texel efficiency |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const BenchRow& r : rows) {
    const bool reference = r.kind == RowKind::Reference, plain = r.kind == RowKind::Plain;
    table += "| " + r.scene + " | " + configText(r) + " | " + number(r.cpuMs.median, "%.2f") + " [" +
             number(r.cpuMs.min, "%.2f") + ", " + number(r.cpuMs.max, "%.2f") + "] | " +
             ratioText(r.plainRatio) + " | " +
             (reference ? std::string("-") : number(r.gpuMs.median, "%.2f")) +
             " | " + std::to_string(r.reflections) + " | " + std::to_string(r.texels) + " | " +
             number(megabytes(r.textureBytes), "%.2f") + " | " +
             (reference ? std::string("(exact)") : plain ? std::string("-") : number(r.psnr, "%.2f")) +
             " | " +
             (reference ? std::string("(exact)")
              : plain || !std::isfinite(r.curvedPsnr) ? std::string("-")
                                                      : number(r.curvedPsnr, "%.2f")) +
             " | " + (plain ? std::string("-") : number(r.rmse, "%.4f")) + " | " +
             (r.pareto ? "yes" : "") + " | " +
             (reference || plain ? std::string("-") : number(r.texelEfficiency, "%.2f")) +
             " |\n";
  }
  return table;
}

}  // namespace specula::bench
