// The summary, figures and report of a finished study (batch.h).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <sstream>

#include "batch.h"
#include "mmgkit/app/report.h"
#include "mmgkit/app/svg_plot.h"

namespace mmgkit::app::cli {
namespace {

std::string G(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", digits, v);
  return b;
}

std::string Label(const StudyParameter& p) {
  return p.name + (p.unit.empty() ? "" : " [" + p.unit + "]");
}

// The numeric values of output k over the successful runs.
std::vector<double> Numbers(const std::vector<StudyRow>& rows, std::size_t k) {
  std::vector<double> v;
  for (const StudyRow& r : rows)
    if (r.ok && r.outputs[k].present && !r.outputs[k].is_text) v.push_back(r.outputs[k].number);
  return v;
}

// Crosses at (x, y) as one series broken by NaN (as the validation scatter plots draw them).
void Cross(Series& s, double x, double y, double ax, double ay) {
  const double nan = std::nan("");
  s.x.insert(s.x.end(), {x - ax, x + ax, nan, x, x, nan});
  s.y.insert(s.y.end(), {y, y, nan, y - ay, y + ay, nan});
}

}  // namespace

StudySummary SummariseStudy(const Study& study, const std::vector<StudyRow>& rows) {
  StudySummary out;
  nlohmann::json& j = out.json;
  std::ostringstream text;
  long failed = 0, diverged = 0;
  for (const StudyRow& r : rows) {
    failed += !r.ok;
    diverged += r.simulation_failed;
  }
  const long total = StudyRunCount(study);
  j["study"] = study.name;
  j["study_file"] = study.path;
  j["runs"] = total;
  j["runs_done"] = rows.size();
  j["runs_failed"] = failed;
  j["runs_diverged"] = diverged;  // of the failed: the simulation diverged (not a rejected input)
  j["seed"] = study.seed;
  j["unfinished"] = static_cast<long>(rows.size()) < total;
  text << study.name << ": " << rows.size() << " of " << total << " runs";
  if (failed)
    text << ", " << failed << " failed (" << diverged << " diverged, " << failed - diverged
         << " with an input the command refused; their errors in the table)";
  text << "\n";
  if (failed > diverged)
    text << "  warning: " << failed - diverged
         << " runs were refused by the command (see the errors below): the study's ranges "
            "reach inputs the model does not take\n";
  if (static_cast<long>(rows.size()) < total)
    text << "  warning: the study is unfinished: the statistics and figures are of the runs done "
            "only (the first draws at every grid point)\n";
  nlohmann::json outputs = nlohmann::json::object();
  char line[320];
  std::snprintf(line, sizeof line, "  %-36s %7s %7s %10s %10s %10s %10s %10s %10s %10s\n", "output",
                "n", "missing", "mean", "sd", "min", "p5", "p50", "p95", "max");
  text << line;
  for (std::size_t k = 0; k < study.outputs.size(); ++k) {
    const std::string& name = study.outputs[k];
    std::vector<double> v = Numbers(rows, k);
    std::map<std::string, long> texts;
    for (const StudyRow& r : rows)
      if (r.ok && r.outputs[k].present && r.outputs[k].is_text) ++texts[r.outputs[k].text];
    long missing = 0;  // runs that succeeded without this value (a turn short of 90 deg)
    for (const StudyRow& r : rows) missing += r.ok && !r.outputs[k].present;
    long text_count = 0;
    for (const auto& [value, n] : texts) text_count += n;
    nlohmann::json o;
    o["count"] = v.size();
    o["missing"] = missing;
    if (text_count) o["text_count"] = text_count;
    if (!texts.empty()) {
      nlohmann::json t = nlohmann::json::object();
      for (const auto& [value, n] : texts) t[value] = n;
      o["texts"] = t;
      text << "  " << name << ":";
      for (const auto& [value, n] : texts) text << " \"" << value << "\" " << n << " runs;";
      text << "\n";
    }
    if (!v.empty()) {
      std::sort(v.begin(), v.end());
      double mean = 0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      const double sd =
          v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : std::nan("");
      o["mean"] = mean;
      o["sd"] = v.size() > 1 ? nlohmann::json(sd) : nlohmann::json(nullptr);
      o["min"] = v.front();
      o["max"] = v.back();
      nlohmann::json pct;
      for (double p : {1.0, 5.0, 25.0, 50.0, 75.0, 95.0, 99.0})
        pct["p" + G(p, 3)] = Percentile(v, p / 100);
      o["percentiles"] = pct;
      std::snprintf(line, sizeof line, "  %-36s %7zu %7ld %10s %10s %10s %10s %10s %10s %10s\n",
                    name.c_str(), v.size(), missing, G(mean).c_str(), G(sd).c_str(),
                    G(v.front()).c_str(), G(Percentile(v, 0.05)).c_str(),
                    G(Percentile(v, 0.5)).c_str(), G(Percentile(v, 0.95)).c_str(),
                    G(v.back()).c_str());
      text << line;
    } else if (texts.empty()) {
      text << "  " << name << ": no value in any run\n";
    }
    outputs[name] = o;
  }
  j["outputs"] = outputs;
  nlohmann::json ex = nlohmann::json::array();
  for (const StudyExceedance& e : study.exceedances) {
    const std::size_t k = static_cast<std::size_t>(
        std::find(study.outputs.begin(), study.outputs.end(), e.output) - study.outputs.begin());
    const std::vector<double> v = Numbers(rows, k);
    long hits = 0, missing = 0;
    for (double x : v) hits += e.below ? x < e.threshold : x > e.threshold;
    for (const StudyRow& r : rows) missing += r.ok && !r.outputs[k].present;
    const long n = static_cast<long>(v.size());
    nlohmann::json x = {{"output", e.output}, {e.below ? "below" : "above", e.threshold},
                        {"runs", n},          {"exceeding", hits},
                        {"missing", missing}, {"failed", failed}};
    const std::string what = e.output + (e.below ? " < " : " > ") + G(e.threshold, 6);
    if (n > 0) {
      const auto [lo, hi] = ClopperPearson(hits, n);
      x["probability"] = static_cast<double>(hits) / static_cast<double>(n);
      x["confidence_95"] = {lo, hi};
      std::snprintf(line, sizeof line,
                    "  P(%s) = %s (%ld of %ld runs), 95 %% interval [%s, %s] (Clopper-Pearson)\n",
                    what.c_str(), G(static_cast<double>(hits) / static_cast<double>(n)).c_str(),
                    hits, n, G(lo).c_str(), G(hi).c_str());
      text << line;
    } else {
      text << "  P(" << what << "): no run has a value\n";
    }
    // The runs without a value may be the worst ones: the bound if every one of them exceeded.
    if (failed + missing > 0) {
      const long m = failed + missing;
      const double worst_upper = ClopperPearson(hits + m, n + m).second;
      x["worst_case_upper_95"] = worst_upper;
      x["note"] =
          "failed runs and runs without the value are left out of the probability; "
          "worst_case_upper_95 counts them all as exceeding";
      text << "    (left out: " << failed << " failed, " << missing
           << " without the value; counted as exceeding, the 95 % upper bound would be "
           << G(worst_upper) << ")\n";
    }
    ex.push_back(x);
  }
  j["exceedance"] = ex;
  // Distinct warnings and errors with the number of runs that had them.
  std::map<std::string, long> warnings, errors;
  for (const StudyRow& r : rows) {
    if (!r.error.empty()) ++errors[r.error];
    std::size_t start = 0;
    while (start < r.warnings.size()) {
      const std::size_t bar = r.warnings.find(" | ", start);
      ++warnings[r.warnings.substr(start, bar == std::string::npos ? bar : bar - start)];
      if (bar == std::string::npos) break;
      start = bar + 3;
    }
  }
  nlohmann::json w = nlohmann::json::object(), e = nlohmann::json::object();
  for (const auto& [m, n] : warnings) {
    w[m] = n;
    text << "  warning (" << n << " runs): " << m << "\n";
  }
  for (const auto& [m, n] : errors) {
    e[m] = n;
    text << "  error (" << n << " runs): " << m << "\n";
  }
  j["warnings"] = w;
  j["errors"] = e;
  out.text = text.str();
  return out;
}

std::vector<std::pair<std::string, std::string>> StudyFigures(const Study& study,
                                                              const std::vector<StudyRow>& rows) {
  std::vector<std::pair<std::string, std::string>> figures;
  std::vector<const StudyRow*> ok;
  for (const StudyRow& r : rows)
    if (r.ok) ok.push_back(&r);
  for (std::size_t k = 0; k < study.outputs.size(); ++k) {
    std::vector<double> v = Numbers(rows, k);
    if (v.size() < 2) continue;
    std::sort(v.begin(), v.end());
    const std::string& name = study.outputs[k];
    std::string file = name;
    std::replace(file.begin(), file.end(), '.', '_');
    // Histogram: Freedman-Diaconis bin width 2 IQR n^(-1/3), 5 to 60 bins, as a step outline.
    const double lo = v.front(), hi = v.back();
    if (hi > lo) {
      const double iqr = Percentile(v, 0.75) - Percentile(v, 0.25);
      const double n = static_cast<double>(v.size());
      int bins = iqr > 0 ? static_cast<int>(std::ceil((hi - lo) / (2 * iqr / std::cbrt(n)))) : 20;
      bins = std::clamp(bins, 5, 60);
      const double w = (hi - lo) / bins;
      std::vector<long> count(static_cast<std::size_t>(bins), 0);
      for (double x : v)
        ++count[std::min<std::size_t>(static_cast<std::size_t>((x - lo) / w), bins - 1)];
      Plot plot;
      plot.title = name + " (" + std::to_string(v.size()) + " runs)";  // the page names the study
      plot.x_label = name;
      plot.y_label = "runs per bin";
      Series s;
      s.label = "runs, bins of " + G(w, 3);
      s.x.push_back(lo);
      s.y.push_back(0);
      for (int b = 0; b < bins; ++b) {
        const double c = static_cast<double>(count[static_cast<std::size_t>(b)]);
        s.x.insert(s.x.end(), {lo + b * w, lo + (b + 1) * w});
        s.y.insert(s.y.end(), {c, c});
      }
      s.x.push_back(hi);
      s.y.push_back(0);
      plot.series.push_back(s);
      for (const StudyExceedance& e : study.exceedances)
        if (e.output == name && e.threshold >= lo - (hi - lo) && e.threshold <= hi + (hi - lo)) {
          Series t;
          t.label = std::string("threshold (") + (e.below ? "below " : "above ") +
                    G(e.threshold, 6) + ")";
          t.color = "#d62728";
          t.dashed = true;
          double top = 0;
          for (long c : count) top = std::max(top, static_cast<double>(c));
          t.x = {e.threshold, e.threshold};
          t.y = {0, top};
          plot.series.push_back(t);
        }
      plot.legend_below = true;
      figures.emplace_back("histogram_" + file + ".svg", RenderSvg(plot, 760, 480));
    }
    // Against each parameter: at most 2000 runs, every m-th in run order.
    for (std::size_t p = 0; p < study.parameters.size(); ++p) {
      const StudyParameter& par = study.parameters[p];
      if (par.kind == StudyParameter::Kind::kSeed) continue;
      std::vector<std::pair<double, double>> xy;
      for (const StudyRow* r : ok)
        if (r->outputs[k].present && !r->outputs[k].is_text)
          xy.emplace_back(r->parameters[p], r->outputs[k].number);
      if (xy.size() < 2) continue;
      // At most about 2000 crosses: each run kept with probability 2000 / n by a hash of its
      // number (an every-m-th choice would alias with a grid).
      const std::size_t keep_one_in = (xy.size() + 1999) / 2000;
      double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
      for (const auto& [x, y] : xy) {
        x0 = std::min(x0, x);
        x1 = std::max(x1, x);
        y0 = std::min(y0, y);
        y1 = std::max(y1, y);
      }
      Plot plot;
      plot.title = name + " against " + par.name;
      plot.x_label = Label(par);
      plot.y_label = name;
      Series s;
      s.label = "a run" + std::string(keep_one_in > 1 ? " (a sample of about one in " +
                                                            std::to_string(keep_one_in) + " shown)"
                                                      : "");
      const double ax = 0.006 * std::max(x1 - x0, 1e-12), ay = 0.008 * std::max(y1 - y0, 1e-12);
      for (std::size_t i = 0; i < xy.size(); ++i)
        if (keep_one_in == 1 ||
            (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull >> 40) % keep_one_in == 0)
          Cross(s, xy[i].first, xy[i].second, ax, ay);
      plot.series.push_back(s);
      plot.legend_below = true;
      std::string pfile = par.name;
      for (char& c : pfile)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      while (!pfile.empty() && pfile[0] == '_') pfile.erase(0, 1);
      figures.emplace_back(file + "_against_" + pfile + ".svg", RenderSvg(plot, 760, 480));
    }
  }
  return figures;
}

std::string StudyReportHtml(const Study& study, const StudySummary& summary,
                            const std::vector<std::pair<std::string, std::string>>& figures) {
  const nlohmann::json& j = summary.json;
  std::ostringstream os;
  os << HtmlPageStart(study.name) << "<h1>" << EscapeXml(study.name) << "</h1>\n";
  if (!study.description.empty()) os << "<p>" << EscapeXml(study.description) << "</p>\n";
  std::string base;
  for (const std::string& w : study.command) base += (base.empty() ? "" : " ") + w;
  if (j["unfinished"].get<bool>())
    os << "<p><b>Unfinished study:</b> the tables and figures are of the runs done only (the "
          "first draws at every grid point). Run the same command again to finish it.</p>\n";
  if (j["runs_failed"].get<long>() > j["runs_diverged"].get<long>())
    os << "<p><b>Warning:</b> " << j["runs_failed"].get<long>() - j["runs_diverged"].get<long>()
       << " runs were refused by the command (their errors below).</p>\n";
  os << "<p>Base run: <code>mmgkit " << EscapeXml(base) << "</code>; " << j["runs_done"] << " of "
     << j["runs"] << " runs done, " << j["runs_failed"] << " failed; seed " << study.seed
     << ". The table of every run is <a href=\"results.csv\">"
     << "results.csv</a>.</p>\n<h2>Parameters</h2>\n<table><tr><th>parameter</th><th>varied</th>"
        "</tr>\n";
  for (const StudyParameter& p : study.parameters) {
    std::string how;
    switch (p.kind) {
      case StudyParameter::Kind::kValues:
        how = std::to_string(p.values.size()) + " values from " + G(p.values.front(), 6) + " to " +
              G(p.values.back(), 6);
        break;
      case StudyParameter::Kind::kUniform:
        how = "uniform in [" + G(p.a, 6) + ", " + G(p.b, 6) + "]";
        break;
      case StudyParameter::Kind::kNormal:
        how = "normal, mean " + G(p.a, 6) + ", sd " + G(p.b, 6);
        if (p.lower > -1e300 || p.upper < 1e300)
          how += ", truncated to [" + G(p.lower, 6) + ", " + G(p.upper, 6) + "]";
        break;
      case StudyParameter::Kind::kVonMises:
        how = "von Mises, mean " + G(p.a, 6) + ", kappa " + G(p.b, 6);
        break;
      case StudyParameter::Kind::kSeed:
        how = "a fresh seed for every run";
        break;
    }
    os << "<tr><td>" << EscapeXml(Label(p)) << "</td><td>" << EscapeXml(how) << "</td></tr>\n";
  }
  os << "</table>\n<h2>Outputs</h2>\n<table><tr><th>output</th><th>n</th><th>missing</th>"
        "<th>mean</th><th>sd</th><th>min</th><th>p5</th><th>p50</th><th>p95</th><th>max</th></"
        "tr>\n";
  for (const std::string& name : study.outputs) {
    const nlohmann::json& o = j["outputs"][name];
    os << "<tr><td>" << EscapeXml(name) << "</td><td>" << o["count"] << "</td><td>" << o["missing"]
       << "</td>";
    if (o.contains("mean")) {
      const nlohmann::json& p = o["percentiles"];
      for (double v :
           {o["mean"].get<double>(), o["sd"].is_null() ? std::nan("") : o["sd"].get<double>(),
            o["min"].get<double>(), p["p5"].get<double>(), p["p50"].get<double>(),
            p["p95"].get<double>(), o["max"].get<double>()})
        os << "<td>" << G(v) << "</td>";
    } else {
      os << "<td colspan=\"7\">" << (o.contains("texts") ? EscapeXml(o["texts"].dump()) : "-")
         << "</td>";
    }
    os << "</tr>\n";
  }
  os << "</table>\n";
  if (!j["exceedance"].empty()) {
    os << "<h2>Exceedance probabilities</h2>\n<table><tr><th>event</th><th>runs</th>"
          "<th>exceeding</th><th>probability</th><th>95 % interval (Clopper-Pearson)</th>"
          "<th>left out (failed, no value)</th><th>95 % upper bound if they all exceeded</th>"
          "</tr>\n";
    for (const nlohmann::json& e : j["exceedance"]) {
      const bool below = e.contains("below");
      os << "<tr><td>" << EscapeXml(e["output"].get<std::string>()) << (below ? " &lt; " : " &gt; ")
         << G(e[below ? "below" : "above"].get<double>(), 6) << "</td><td>" << e["runs"]
         << "</td><td>" << e["exceeding"] << "</td>";
      if (e.contains("probability"))
        os << "<td>" << G(e["probability"].get<double>()) << "</td><td>["
           << G(e["confidence_95"][0].get<double>()) << ", "
           << G(e["confidence_95"][1].get<double>()) << "]</td>";
      else
        os << "<td>-</td><td>-</td>";
      os << "<td>" << e["failed"] << ", " << e["missing"] << "</td><td>"
         << (e.contains("worst_case_upper_95") ? G(e["worst_case_upper_95"].get<double>())
                                               : std::string("-"))
         << "</td></tr>\n";
    }
    os << "</table>\n";
  }
  if (!j["warnings"].empty() || !j["errors"].empty()) {
    os << "<h2>Warnings and errors</h2>\n<ul>\n";
    for (const auto& [m, n] : j["warnings"].items())
      os << "<li>warning in " << n << " runs: " << EscapeXml(m) << "</li>\n";
    for (const auto& [m, n] : j["errors"].items())
      os << "<li>error in " << n << " runs: " << EscapeXml(m) << "</li>\n";
    os << "</ul>\n";
  }
  os << "<h2>Figures</h2>\n";
  for (const auto& [file, svg] : figures)
    os << "<figure><img src=\"" << EscapeXml(file) << "\" alt=\"" << EscapeXml(file)
       << "\"></figure>\n";
  os << "</body></html>\n";
  return os.str();
}

}  // namespace mmgkit::app::cli
