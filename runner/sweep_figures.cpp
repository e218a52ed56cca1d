#include <cstdio>

#include "sweep_figures.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>

#include "config/schema.hpp"
#include "config/value_codec.hpp"
#include "experiment.hpp"
#include "figures.hpp"
#include "robot_config.hpp"

namespace pab::runner {

namespace fs = std::filesystem;

namespace {

std::optional<double> numberOf(const std::string& text) {
  try {
    std::size_t used = 0;
    const double x = std::stod(text, &used);
    return used == text.size() ? std::optional<double>(x) : std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string gnuplotQuoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string axisLabelWithUnit(const SweepAxis& axis) {
  // Metrics carry no unit in code (Metrics holds names and values only), so
  // the y axes stay bare metric names; the keys have theirs in the schema.
  const std::vector<config::SchemaRow> rows =
      axis.robot ? config::schemaOf(RobotConfig{}) : config::schemaOf(Experiment{});
  for (const config::SchemaRow& row : rows)
    if (row.key == axis.key && !row.unit.empty() && row.unit != "-") return axis.label() + " [" + row.unit + "]";
  return axis.label();
}

std::vector<std::string> drawSweepFigures(const fs::path& directory, const std::vector<SweepAxis>& axes,
                                          const std::vector<SweepPoint>& points,
                                          const std::vector<std::string>& metrics) {
  if (axes.empty() || points.size() < 2 || metrics.empty()) return {};
  for (const SweepPoint& p : points)
    if (!numberOf(p.values[0])) {
      std::fprintf(stderr, "pab sweep: no figures: the first axis (%s) takes values that are not numbers (%s); "
                           "sweep.md and sweep.csv have the table\n",
                   axes[0].label().c_str(), p.values[0].c_str());
      return {};
    }
  // The x axis names every key that moves with the first (--vary 'a,b=[[..],[..]]'),
  // each with its unit from the schema.
  std::string x_label = axisLabelWithUnit(axes[0]);
  for (std::size_t a = 1; a < axes.size(); ++a)
    if (axes[a].group == axes[0].group) x_label += ", " + axisLabelWithUnit(axes[a]) + " with it";

  // Curves: the points that share the other axes' values, each sorted by its
  // x value below (the values come in the order given: [30, 10, 20]).
  std::vector<std::string> curve_labels;
  std::vector<std::vector<const SweepPoint*>> curves;
  for (const SweepPoint& p : points) {
    std::string label;
    for (std::size_t a = 1; a < axes.size(); ++a)
      if (axes[a].group != axes[0].group)  // keys moving with the first axis are on the x axis already
        label += (label.empty() ? "" : ", ") + axes[a].label() + "=" + p.values[a];
    std::size_t c = 0;
    while (c < curve_labels.size() && curve_labels[c] != label) ++c;
    if (c == curve_labels.size()) {
      curve_labels.push_back(label);
      curves.emplace_back();
    }
    curves[c].push_back(&p);
  }
  for (auto& curve : curves)
    std::stable_sort(curve.begin(), curve.end(), [](const SweepPoint* a, const SweepPoint* b) {
      return *numberOf(a->values[0]) < *numberOf(b->values[0]);
    });

  const fs::path figures = directory / "figures";
  fs::create_directories(figures);
  std::string script = "set terminal pngcairo size 900,600 noenhanced\nset grid\nset key outside right\n";
  std::vector<std::string> without_data;
  for (const std::string& metric : metrics) {
    // gnuplot stops the whole script at a plot without a single point.
    const bool has_data = std::any_of(points.begin(), points.end(), [&](const SweepPoint& p) {
      const double* v = p.run.metrics.find(metric);
      return v && std::isfinite(*v);
    });
    if (!has_data) {
      without_data.push_back(metric);
      continue;
    }
    const fs::path data = figures / (metric + ".dat");
    std::ofstream out(data);
    out << "# " << axes[0].label() << " " << metric << ", one block per curve\n";
    for (const auto& curve : curves) {
      for (const SweepPoint* p : curve) {
        const double* v = p->run.metrics.find(metric);
        out << p->values[0] << " " << (v && !std::isnan(*v) ? config::formatDouble(*v) : "NaN") << "\n";
      }
      out << "\n\n";
    }
    script += "set output " + gnuplotQuoted((figures / (metric + ".png")).string()) + "\n";
    script += "set xlabel " + gnuplotQuoted(x_label) + "\nset ylabel " + gnuplotQuoted(metric) + "\n";
    script += "set title " + gnuplotQuoted(metric + " over the sweep") + "\nplot ";
    for (std::size_t c = 0; c < curves.size(); ++c)
      script += (c ? ", " : "") + gnuplotQuoted(data.string()) + " index " + std::to_string(c) +
                " using 1:2 with linespoints pt 7 " +
                (curve_labels[c].empty() ? std::string("notitle") : "title " + gnuplotQuoted(curve_labels[c]));
    script += "\n";
  }
  if (without_data.size() < metrics.size()) runGnuplot(script);
  return without_data;
}

}  // namespace pab::runner
