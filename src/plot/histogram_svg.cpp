#include "plot/histogram_svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "plot/quality_samples.h"
#include "plot/svg.h"

namespace tetfront::plot {
namespace {

constexpr int kBins = 20;
constexpr double kPanelWidth = 320, kPanelHeight = 270, kTitleHeight = 36;
// Plot area inside a panel: room for the title, tick labels and axis label.
constexpr double kLeft = 56, kRight = 14, kTop = 40, kBottom = 46;

std::string format(const char* fmt, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

std::string count_text(std::size_t n) { return std::to_string(n); }

double mean_of(const std::vector<double>& values) {
  double sum = 0;
  std::size_t n = 0;
  for (const double x : values)
    if (std::isfinite(x)) sum += x, ++n;
  return n > 0 ? sum / n : std::nan("");
}

std::vector<double> divided(const std::vector<double>& values, double by) {
  std::vector<double> out;
  out.reserve(values.size());
  for (const double x : values) out.push_back(x / by);
  return out;
}

// A round step (1, 2 or 5 × 10^k) that splits [0, top] into at most ~5 ticks.
double tick_step(double top) {
  const double raw = top / 5;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

struct Panel {
  double x, y;             // top-left corner in the picture
  std::string title;       // e.g. "(a) σ_min"
  std::string axis_label;  // the x axis
  std::string unit_label;  // "tets" or "edges"
};

// Frame, ticks and labels of the axes; returns the y scale (pixels per count).
double draw_axes(SvgDocument& svg, const Panel& p, const Histogram& h, double count_top) {
  const double x0 = p.x + kLeft, x1 = p.x + kPanelWidth - kRight;
  const double y0 = p.y + kPanelHeight - kBottom, y1 = p.y + kTop;
  svg.line(x0, y0, x1, y0, "black");
  svg.line(x0, y0, x0, y1, "black");
  for (int k = 0; k <= 4; ++k) {
    const double value = h.lo + (h.hi - h.lo) * k / 4;
    const double x = x0 + (x1 - x0) * k / 4;
    svg.line(x, y0, x, y0 + 4, "black");
    svg.text(x, y0 + 16, format("%.2f", value), 10, "middle");
  }
  const double step = std::max(1.0, tick_step(count_top));  // counts are whole
  const double scale = (y0 - y1) / count_top;
  for (double c = 0; c <= count_top + 1e-9; c += step) {
    svg.line(x0 - 4, y0 - c * scale, x0, y0 - c * scale, "black");
    svg.text(x0 - 6, y0 - c * scale + 3.5, format("%.0f", c), 10, "end");
  }
  svg.text((x0 + x1) / 2, y0 + 34, p.axis_label, 12, "middle");
  svg.text(p.x + 14, (y0 + y1) / 2, p.unit_label, 12, "middle", -90);
  svg.text(p.x + kPanelWidth / 2, p.y + 22, p.title, 14, "middle");
  return scale;
}

// One histogram: bars, their counts, and the mean as a dashed line.
void draw_panel(SvgDocument& svg, const Panel& p, const Histogram& h, double mean) {
  const std::size_t peak = *std::max_element(h.counts.begin(), h.counts.end());
  // Headroom above the highest bar for its count label.
  const double count_top = std::max(1.0, std::ceil(peak * 1.25));
  const double scale = draw_axes(svg, p, h, count_top);
  const double x0 = p.x + kLeft, y0 = p.y + kPanelHeight - kBottom;
  const double bar = (kPanelWidth - kLeft - kRight) / h.counts.size();
  // The mean first, so that the bars and their counts stay readable over it.
  if (std::isfinite(mean) && mean >= h.lo && mean <= h.hi) {
    const double x = x0 + (mean - h.lo) / (h.hi - h.lo) * bar * h.counts.size();
    svg.line(x, y0, x, p.y + kTop, "#d62728", 1.2);
    // In the right half the label goes left of the line, so it stays in the panel.
    const bool right_half = mean > 0.5 * (h.lo + h.hi);
    svg.text(right_half ? x - 3 : x + 3, p.y + kTop + 9, "μ = " + format("%.3f", mean), 10,
             right_half ? "end" : "start");
  }
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    if (h.counts[b] == 0) continue;
    const double height = h.counts[b] * scale;
    svg.rect(x0 + b * bar + 0.5, y0 - height, bar - 1, height, "#4c78a8");
    svg.text(x0 + (b + 0.5) * bar + 3, y0 - height - 3, count_text(h.counts[b]), 8, "start", -90);
  }
  if (h.outside + h.not_finite > 0)
    svg.text(p.x + kPanelWidth - kRight, p.y + kTop - 4,
             count_text(h.outside + h.not_finite) + " not shown (outside or NaN)", 9, "end");
}

// The counts of the mesh and the fraction of tets above 0.5 of each shape measure.
void draw_summary(SvgDocument& svg, double x, double y, const TetMesh& mesh,
                  const QualitySamples& s) {
  const auto frac_above_half = [](const std::vector<double>& v) {
    const auto n = std::count_if(v.begin(), v.end(), [](double a) { return a > 0.5; });
    return v.empty() ? std::nan("") : double(n) / v.size();
  };
  std::vector<std::string> lines = {
      "vertices: " + count_text(mesh.points.size()),
      "tets: " + count_text(mesh.tets.size()),
      "edges: " + count_text(s.edge_length.size()),
      "bins: " + count_text(kBins) + " per histogram",
      "fraction of tets > 0.5:",
      "σ_min " + format("%.3f", frac_above_half(s.sigma_min)) +
          ", ρ " + format("%.3f", frac_above_half(s.rho)) +
          ", η " + format("%.3f", frac_above_half(s.eta)),
      "mean ℓ: " + format("%.4g", mean_of(s.edge_length)),
      "mean V: " + format("%.4g", mean_of(s.volume)),
  };
  for (std::size_t i = 0; i < lines.size(); ++i)
    svg.text(x + 20, y + kTop + 10 + 22 * i, lines[i], 13);
}

}  // namespace

Histogram bin_values(const std::vector<double>& values, double lo, double hi, int bins) {
  if (bins <= 0 || !(lo < hi)) throw std::invalid_argument("bin_values: needs bins > 0, lo < hi");
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins, 0);
  const double slack = 1e-9 * (hi - lo);
  for (const double x : values) {
    if (!std::isfinite(x)) { ++h.not_finite; continue; }
    if (x < lo - slack || x > hi + slack) { ++h.outside; continue; }
    const double t = (x - lo) / (hi - lo) * bins;
    h.counts[std::clamp(int(std::floor(t)), 0, bins - 1)]++;
  }
  return h;
}

std::pair<double, double> normalised_range(const std::vector<double>& normalised) {
  double lo = 0, hi = 1;
  for (const double x : normalised)
    if (std::isfinite(x)) lo = std::min(lo, x), hi = std::max(hi, x);
  return {std::floor(2 * lo) / 2, std::ceil(2 * hi) / 2};
}

std::string quality_histograms_svg(const TetMesh& mesh, const std::string& title) {
  const QualitySamples s = sample_quality(mesh);
  const int width = int(3 * kPanelWidth), height = int(kTitleHeight + 2 * kPanelHeight);
  SvgDocument svg(width, height);
  svg.text(width / 2.0, 24, title + ": quality of " + count_text(mesh.tets.size()) + " tets", 16,
           "middle");
  const double row_a = kTitleHeight, row_b = kTitleHeight + kPanelHeight;
  const auto shape_panel = [&](int column, const char* name, const std::vector<double>& v) {
    const Panel panel{column * kPanelWidth, row_a, std::string("(a) ") + name, name, "tets"};
    draw_panel(svg, panel, bin_values(v, 0, 1, kBins), mean_of(v));
  };
  shape_panel(0, "σ_min", s.sigma_min);
  shape_panel(1, "ρ", s.rho);
  shape_panel(2, "η", s.eta);
  const auto size_panel = [&](int column, const char* name, const std::vector<double>& v,
                              const char* unit) {
    const std::vector<double> normalised = divided(v, mean_of(v));
    const auto [lo, hi] = normalised_range(normalised);
    const Panel panel{column * kPanelWidth, row_b, std::string("(b) normalised ") + name,
                      std::string(name) + " / μ", unit};
    draw_panel(svg, panel, bin_values(normalised, lo, hi, kBins), mean_of(normalised));
  };
  size_panel(0, "V", s.volume, "tets");
  size_panel(1, "ℓ", s.edge_length, "edges");
  draw_summary(svg, 2 * kPanelWidth, row_b, mesh, s);
  return svg.str();
}

}  // namespace tetfront::plot
