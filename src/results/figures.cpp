#include "results/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

namespace plga::results::figures {

namespace {

constexpr int kPad = 12;  // outer margin of a chart
constexpr int kTickLength = 5;
constexpr int kHeadroom = 30;  // above the plot, room for marks on full-height bars
constexpr int kLabelGap = 8;   // x axis to group labels
constexpr int kSwatch = 14;
constexpr int kLegendRow = 22;
constexpr int kLegendSpacing = 26;
constexpr int kBarGap = 2;  // between bars of one group
constexpr int kMaxBarWidth = 56;
constexpr int kLineWidth = 2;  // error bars, caps and reference dashes
constexpr int kDash = 9, kDashGap = 6;
constexpr int kMaxTicks = 200;
constexpr int kPanelPad = 8, kPanelGap = 10;
constexpr int kMaxPanelSide = 1 << 15;

int font_of(bool bold) { return bold ? cv::FONT_HERSHEY_DUPLEX : cv::FONT_HERSHEY_SIMPLEX; }

struct Extent {
  int width = 0, height = 0, baseline = 0;  // height above the baseline, baseline below it
};

Extent measure(const std::string& text, double scale, bool bold = false) {
  if (text.empty()) return {};
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, font_of(bold), scale, 1, &baseline);
  return {size.width, size.height, baseline};
}

// the size a text item covers; vertical items are rendered upright on a canvas with a 1 px border and turned
cv::Size box_of(const TextItem& item) {
  const Extent e = measure(item.text, item.scale, item.bold);
  if (item.vertical) return {e.height + e.baseline + 2, e.width + 2};
  return {e.width, e.height + e.baseline};
}

// the largest scale from `start` down to `least` in steps of 0.05 at which the text is at most `width` wide
double fit_scale(const std::string& text, double start, double least, int width, bool bold = false) {
  double scale = start;
  while (scale > least + 1e-9 && measure(text, scale, bold).width > width) scale -= 0.05;
  return scale;
}

TextItem centred(const std::string& text, double scale, int centre_x, int baseline_y, bool bold = false) {
  return {text, {centre_x - measure(text, scale, bold).width / 2, baseline_y}, scale, bold, false};
}

void draw_text(cv::Mat& image, const TextItem& item) {
  if (item.text.empty()) return;
  const int font = font_of(item.bold);
  if (!item.vertical) {
    cv::putText(image, item.text, item.origin, font, item.scale, kTextColor, 1, cv::LINE_AA);
    return;
  }
  const Extent e = measure(item.text, item.scale, item.bold);
  cv::Mat upright(e.height + e.baseline + 2, e.width + 2, CV_8UC3, kWhite);
  cv::putText(upright, item.text, {1, e.height + 1}, font, item.scale, kTextColor, 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(upright, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Rect target = cv::Rect(item.origin, turned.size()) & cv::Rect(0, 0, image.cols, image.rows);
  if (target.empty()) return;
  // dark text on white: the darker pixel wins, so gridlines under the text survive
  cv::Mat destination = image(target);
  cv::min(destination, turned(cv::Rect(target.tl() - item.origin, target.size())), destination);
}

void fill(cv::Mat& image, const cv::Rect& rect, const cv::Scalar& color) {
  const cv::Rect clipped = rect & cv::Rect(0, 0, image.cols, image.rows);
  if (!clipped.empty()) image(clipped).setTo(color);
}

std::string quoted(const std::string& label) { return "'" + label + "'"; }

std::string number(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

void validate(const BarChart& chart) {
  if (!std::isfinite(chart.y_min) || !std::isfinite(chart.y_max))
    throw std::invalid_argument("bar chart: y_min and y_max must be finite");
  if (chart.y_max <= chart.y_min)
    throw std::invalid_argument("bar chart: y_max (" + number(chart.y_max) + ") must be greater than y_min (" +
                                number(chart.y_min) + ")");
  if (!std::isfinite(chart.y_tick) || chart.y_tick <= 0)
    throw std::invalid_argument("bar chart: y_tick must be positive, got " + number(chart.y_tick));
  if ((chart.y_max - chart.y_min) / chart.y_tick > kMaxTicks)
    throw std::invalid_argument("bar chart: y_tick " + number(chart.y_tick) + " gives more than " +
                                std::to_string(kMaxTicks) + " ticks over the y range");
  if (chart.reference_line && !std::isfinite(*chart.reference_line))
    throw std::invalid_argument("bar chart: reference_line must be finite");
  for (const BarGroup& group : chart.groups) {
    if (group.bars.size() != chart.series.size())
      throw std::invalid_argument("bar chart: group " + quoted(group.label) + " has " +
                                  std::to_string(group.bars.size()) + " bars but there are " +
                                  std::to_string(chart.series.size()) + " series");
    for (std::size_t s = 0; s < group.bars.size(); ++s) {
      const Bar& bar = group.bars[s];
      if (!bar.present) continue;
      const std::string where =
          "bar chart: group " + quoted(group.label) + ", series " + quoted(chart.series[s].name) + ": ";
      if (!std::isfinite(bar.value)) throw std::invalid_argument(where + "value must be finite");
      if (!std::isfinite(bar.error) || bar.error < 0)
        throw std::invalid_argument(where + "error must be finite and >= 0, got " + number(bar.error));
    }
  }
}

// fewest decimals that print every multiple of the tick exactly
int decimals_for(double tick) {
  for (int d = 0; d < 6; ++d) {
    const double scaled = tick * std::pow(10.0, d);
    if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, std::fabs(scaled))) return d;
  }
  return 6;
}

// the two-line split of a label at a space (dropped) or after '-', '_' or '/' (kept) that keeps the wider line
// narrowest; empty when the label has no such break
std::vector<std::string> best_split(const std::string& label, double scale) {
  std::vector<std::string> best;
  int best_width = 0;
  for (std::size_t i = 0; i + 1 < label.size(); ++i) {
    const char c = label[i];
    std::string first, second;
    if (c == ' ') {
      first = label.substr(0, i), second = label.substr(i + 1);
    } else if (c == '-' || c == '_' || c == '/') {
      first = label.substr(0, i + 1), second = label.substr(i + 1);
    } else {
      continue;
    }
    const int wider = std::max(measure(first, scale).width, measure(second, scale).width);
    if (best.empty() || wider < best_width) best_width = wider, best = {first, second};
  }
  return best;
}

int widest(const std::vector<std::string>& lines, double scale) {
  int width = 0;
  for (const std::string& line : lines) width = std::max(width, measure(line, scale).width);
  return width;
}

// a label on one line, or on two when allowed; empty when it does not fit `width`
std::vector<std::string> wrap(const std::string& label, double scale, int width, int max_lines) {
  if (measure(label, scale).width <= width) return {label};
  if (max_lines < 2) return {};
  std::vector<std::string> lines = best_split(label, scale);
  if (lines.empty() || widest(lines, scale) > width) return {};
  return lines;
}

struct LabelStyle {
  double scale = 0.5;
  bool vertical = false;
  std::vector<std::vector<std::string>> lines;  // per group
};

// the first style, in order of preference, at which every group label fits its slot
LabelStyle fit_labels(const std::vector<BarGroup>& groups, int width) {
  static constexpr std::pair<double, int> kTries[] = {{0.5, 1}, {0.45, 1}, {0.5, 2}, {0.45, 2}, {0.4, 2}, {0.35, 2}};
  for (const auto& [scale, max_lines] : kTries) {
    LabelStyle style{scale, false, {}};
    bool fits = true;
    for (const BarGroup& group : groups) {
      if (group.label.empty()) {
        style.lines.push_back({});
        continue;
      }
      style.lines.push_back(wrap(group.label, scale, width, max_lines));
      if (style.lines.back().empty()) fits = false;
    }
    if (fits) return style;
  }
  // turned labels: shrink a little when long so the plot keeps most of the height
  int longest = 0;
  for (const BarGroup& group : groups) longest = std::max(longest, measure(group.label, 0.45).width);
  LabelStyle style{longest > 170 ? 0.4 : 0.45, true, {}};
  for (const BarGroup& group : groups) style.lines.push_back({group.label});
  return style;
}

// integer nearest-neighbour magnification of an RGB image into `target` (already factor times its size)
void magnify(const cv::Mat& rgb, int factor, cv::Mat target) {
  for (int y = 0; y < target.rows; ++y) {
    const cv::Vec3b* source = rgb.ptr<cv::Vec3b>(y / factor);
    cv::Vec3b* row = target.ptr<cv::Vec3b>(y);
    for (int x = 0; x < target.cols; ++x) row[x] = source[x / factor];
  }
}

}  // namespace

int ChartLayout::row_of(double value) const {
  const double clamped = std::clamp(value, y_min, y_max);
  const double fraction = (clamped - y_min) / (y_max - y_min);
  return plot.y + plot.height - static_cast<int>(std::lround(fraction * plot.height));
}

namespace {

constexpr double kTickScale = 0.45;
constexpr double kLegendScale = 0.5;
constexpr double kReferenceScale = 0.45;

// the y axis's ticks from y_min to y_max, their texts with the tick step's decimals (rows set later)
std::vector<Tick> tick_marks(const BarChart& chart) {
  std::vector<Tick> ticks;
  const int decimals = decimals_for(chart.y_tick);
  const auto first = static_cast<long>(std::ceil(chart.y_min / chart.y_tick - 1e-9));
  const auto last = static_cast<long>(std::floor(chart.y_max / chart.y_tick + 1e-9));
  for (long k = first; k <= last; ++k) {
    double value = static_cast<double>(k) * chart.y_tick;
    if (k == 0) value = 0;  // no "-0.0"
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
    ticks.push_back({value, 0, {buffer, {}, kTickScale, false, false}});
  }
  return ticks;
}

// the legend's series per row, wrapped to the image's width; `widths` gets each row's width
std::vector<std::vector<int>> legend_rows(const BarChart& chart, int width, std::vector<int>& widths) {
  std::vector<std::vector<int>> rows;
  for (int s = 0; s < static_cast<int>(chart.series.size()); ++s) {
    const int entry = kSwatch + 6 + measure(chart.series[s].name, kLegendScale).width;
    if (rows.empty() || widths.back() + kLegendSpacing + entry > width - 2 * kPad) {
      rows.emplace_back();
      widths.push_back(-kLegendSpacing);
    }
    rows.back().push_back(s);
    widths.back() += kLegendSpacing + entry;
  }
  return rows;
}

// one bar at column x of the plot `out` (its rows known): the bar, its whisker and caps, its mark
BarGeometry bar_geometry(const ChartLayout& out, const BarChart& chart, const Bar& bar, int x, int bar_width) {
  BarGeometry geometry;
  if (!bar.present) return geometry;
  const double base = std::clamp(0.0, chart.y_min, chart.y_max);
  const int base_row = out.row_of(base);
  const int value_row = out.row_of(bar.value);
  // at least 2 px, so a present zero differs from an absent bar, and inside the plot when clamped onto
  // the end of the axis it grows from
  const bool rises = base <= chart.y_min || (base < chart.y_max && bar.value >= base);
  if (rises) {
    const int bar_top = std::min(value_row, base_row - 2);
    geometry.bar = {x, bar_top, bar_width, base_row - bar_top};
  } else {
    geometry.bar = {x, base_row + 1, bar_width, std::max(2, value_row - base_row)};
  }
  int mark_top = geometry.bar.y;
  if (bar.error > 0) {
    const int high = out.row_of(bar.value + bar.error), low = out.row_of(bar.value - bar.error);
    const int cap_width = bar_width >= 12 ? (bar_width / 2) & ~1 : std::min(bar_width + 2, 6);
    const int cap_x = x + (bar_width - cap_width) / 2;
    geometry.whisker = {x + (bar_width - kLineWidth) / 2, high - kLineWidth / 2, kLineWidth, low - high + kLineWidth};
    geometry.cap_high = {cap_x, high - kLineWidth / 2, cap_width, kLineWidth};
    geometry.cap_low = {cap_x, low - kLineWidth / 2, cap_width, kLineWidth};
    mark_top = std::min(mark_top, geometry.whisker.y);
  }
  if (!bar.mark.empty()) {
    const double scale = fit_scale(bar.mark, 0.7, 0.4, bar_width + kBarGap + 4);
    geometry.mark = centred(bar.mark, scale, x + bar_width / 2, mark_top - 3);
  }
  return geometry;
}

// group g's label under the axis, centred on `centre`: turned, or on its lines
std::vector<TextItem> group_label(const std::string& text, const LabelStyle& labels, std::size_t g, int centre,
                                  int label_top) {
  std::vector<TextItem> out;
  if (labels.vertical) {
    TextItem item{text, {}, labels.scale, false, true};
    const cv::Size box = box_of(item);
    item.origin = {centre - box.width / 2, label_top};
    if (!item.text.empty()) out.push_back(item);
    return out;
  }
  const Extent extent = measure("Ag", labels.scale);
  const int line = extent.height + extent.baseline + 5;
  for (std::size_t i = 0; i < labels.lines[g].size(); ++i)
    out.push_back(
        centred(labels.lines[g][i], labels.scale, centre, label_top + extent.height + static_cast<int>(i) * line));
  return out;
}

}  // namespace

// the title over the plot and the legend under it, from the top of the image; returns the row below them
int place_title_and_legend(ChartLayout& out, const BarChart& chart, int width, int plot_centre_x) {
  std::vector<int> row_widths;
  const std::vector<std::vector<int>> rows = legend_rows(chart, width, row_widths);
  int top = kPad;
  if (!chart.title.empty()) {
    const double scale = fit_scale(chart.title, 0.75, 0.45, width - 2 * kPad, true);
    const Extent e = measure(chart.title, scale, true);
    // over the plot, unless that would push a long title off the image
    const int centre = std::min(std::max(plot_centre_x, kPad + e.width / 2), width - kPad - e.width / 2);
    out.title = centred(chart.title, scale, centre, top + e.height, true);
    top += e.height + e.baseline + 12;
  }
  const Extent legend_extent = measure("Ag", kLegendScale);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    int x = std::max(kPad, plot_centre_x - row_widths[r] / 2);
    if (x + row_widths[r] > width - kPad) x = std::max(kPad, width - kPad - row_widths[r]);
    const int swatch_y = top + static_cast<int>(r) * kLegendRow + (kLegendRow - kSwatch) / 2;
    for (const int s : rows[r]) {
      const cv::Rect swatch(x, swatch_y, kSwatch, kSwatch);
      const TextItem name{chart.series[s].name,
                          {x + kSwatch + 6, swatch_y + kSwatch / 2 + legend_extent.height / 2},
                          kLegendScale,
                          false,
                          false};
      out.legend.push_back({swatch, name});
      x += kSwatch + 6 + measure(name.text, kLegendScale).width + kLegendSpacing;
    }
  }
  top += static_cast<int>(rows.size()) * kLegendRow;
  return top;
}

// ticks, gridlines and axes around the plot `out.plot`, the y label, the footnote and the reference line
void place_axes(ChartLayout& out, const BarChart& chart, std::optional<TextItem> y_label, double footnote_scale) {
  const int left = out.plot.x, plot_top = out.plot.y, plot_width = out.plot.width, plot_height = out.plot.height;
  const int axis_row = plot_top + plot_height, height = out.size.height;
  const bool has_reference =
      chart.reference_line && *chart.reference_line >= chart.y_min && *chart.reference_line <= chart.y_max;
  for (Tick& tick : out.ticks) {
    tick.row = out.row_of(tick.value);
    const Extent e = measure(tick.text.text, kTickScale);
    tick.text.origin = {left - kTickLength - 4 - e.width, tick.row + e.height / 2};
    if (tick.row < axis_row) out.gridlines.emplace_back(left, tick.row, plot_width, 1);
    out.axes.emplace_back(left - 1 - kTickLength, tick.row, kTickLength, 1);
  }
  // the axes frame the plot's left and bottom edges, just outside it
  out.axes.emplace_back(left - 1, plot_top, 1, plot_height + 1);
  out.axes.emplace_back(left - 1, axis_row, plot_width + 1, 1);
  if (chart.y_min < 0 && chart.y_max > 0) out.axes.emplace_back(left, out.row_of(0.0), plot_width, 1);
  if (y_label) {
    const cv::Size box = box_of(*y_label);
    y_label->origin = {kPad, plot_top + (plot_height - box.height) / 2};
    out.y_label = y_label;
  }
  if (!chart.footnote.empty()) {
    const Extent e = measure(chart.footnote, footnote_scale);
    out.footnote = TextItem{chart.footnote, {left, height - kPad - e.baseline}, footnote_scale, false, false};
  }
  if (has_reference) {
    const int row = out.row_of(*chart.reference_line);
    for (int x = left; x < left + plot_width; x += kDash + kDashGap)
      out.reference_dashes.emplace_back(x, row - kLineWidth / 2, std::min(kDash, left + plot_width - x), kLineWidth);
    if (!chart.reference_label.empty()) {
      const Extent e = measure(chart.reference_label, kReferenceScale);
      out.reference_label =
          TextItem{chart.reference_label, {left + plot_width + 6, row + e.height / 2}, kReferenceScale, false, false};
    }
  }
}

// each group's bars and label in its slot of the plot `out.plot`
void place_groups(ChartLayout& out, const BarChart& chart, const LabelStyle& labels, int slot_width) {
  const int n_series = static_cast<int>(chart.series.size()), n_groups = static_cast<int>(chart.groups.size());
  const int left = out.plot.x, plot_top = out.plot.y, plot_height = out.plot.height;
  const int axis_row = plot_top + plot_height;
  // bars: an even width so whiskers and caps sit exactly in the middle
  for (int g = 0; g < n_groups; ++g) {
    GroupGeometry group;
    const int slot_x = left + g * slot_width;
    group.slot = {slot_x, plot_top, slot_width, plot_height};
    const int inner = slot_width - std::max(6, slot_width / 5);
    int bar_width = n_series > 0 ? (inner - (n_series - 1) * kBarGap) / n_series : 0;
    bar_width = std::max(2, std::min(kMaxBarWidth, bar_width) & ~1);
    const int block = n_series * bar_width + (n_series - 1) * kBarGap;
    const int x0 = slot_x + (slot_width - block) / 2;
    for (int s = 0; s < n_series; ++s)
      group.bars.push_back(
          bar_geometry(out, chart, chart.groups[g].bars[s], x0 + s * (bar_width + kBarGap), bar_width));
    group.label = group_label(chart.groups[g].label, labels, static_cast<std::size_t>(g), slot_x + slot_width / 2,
                              axis_row + 1 + kLabelGap);
    out.groups.push_back(std::move(group));
  }
}

ChartLayout layout(const BarChart& chart) {
  validate(chart);
  ChartLayout out;
  out.y_min = chart.y_min;
  out.y_max = chart.y_max;
  const int n_series = static_cast<int>(chart.series.size());
  const int n_groups = static_cast<int>(chart.groups.size());

  // tick values and texts first: their width sets the left margin
  out.ticks = tick_marks(chart);
  int tick_width = 0;
  for (const Tick& tick : out.ticks) tick_width = std::max(tick_width, measure(tick.text.text, kTickScale).width);

  std::optional<TextItem> y_label;
  if (!chart.y_label.empty())
    y_label = TextItem{chart.y_label, {}, fit_scale(chart.y_label, 0.5, 0.35, 280), false, true};
  const int left = kPad + (y_label ? box_of(*y_label).width + 10 : 0) + tick_width + 4 + kTickLength;
  const bool has_reference =
      chart.reference_line && *chart.reference_line >= chart.y_min && *chart.reference_line <= chart.y_max;
  int right = 24;
  if (has_reference && !chart.reference_label.empty())
    right = std::max(right, measure(chart.reference_label, kReferenceScale).width + 16);

  // width: room for the bars and, when possible, for the labels at full size on at most two lines
  int label_need = 0;
  for (const BarGroup& group : chart.groups) {
    const std::vector<std::string> lines = best_split(group.label, 0.5);
    int need = measure(group.label, 0.5).width;
    if (!lines.empty()) need = std::min(need, widest(lines, 0.5));
    label_need = std::max(label_need, need + 18);
  }
  const int slot_want = std::max(n_series * 28 + 30, label_need);
  const int slot_least = n_series * (2 + kBarGap) + 6;
  int width = std::clamp(left + right + n_groups * slot_want, 900, 1400);
  width = std::max(width, left + right + n_groups * slot_least);
  // equal slots, so every group looks the same; the right margin takes the remainder
  const int slot_width = n_groups > 0 ? (width - left - right) / n_groups : 0;
  const int plot_width = n_groups > 0 ? n_groups * slot_width : width - left - right;
  const LabelStyle labels = fit_labels(chart.groups, slot_width - 14);
  const Extent label_extent = measure("Ag", labels.scale);
  const int label_line = label_extent.height + label_extent.baseline + 5;
  int label_height = 0;
  for (std::size_t g = 0; g < labels.lines.size(); ++g) {
    if (labels.vertical) {
      label_height = std::max(label_height, box_of({chart.groups[g].label, {}, labels.scale, false, true}).height);
    } else {
      label_height = std::max(label_height, static_cast<int>(labels.lines[g].size()) * label_line);
    }
  }

  // rows from the top: title, legend, headroom, plot
  const int top = place_title_and_legend(out, chart, width, left + plot_width / 2);
  const int plot_top = top + kHeadroom;

  // rows from the bottom: footnote, labels; the plot takes what is left of a 500-550 px image
  constexpr double kFootnoteScale = 0.45;
  int footnote_height = 0;
  double footnote_scale = kFootnoteScale;
  if (!chart.footnote.empty()) {
    footnote_scale = fit_scale(chart.footnote, kFootnoteScale, 0.35, width - left - kPad);
    const Extent e = measure(chart.footnote, footnote_scale);
    footnote_height = e.height + e.baseline + 12;
  }
  const int below = 1 + kLabelGap + label_height + footnote_height + kPad;
  const int height = std::max(std::clamp(plot_top + below + 320, 500, 550), plot_top + below + 120);
  const int plot_height = height - plot_top - below;
  out.size = {width, height};
  out.plot = {left, plot_top, plot_width, plot_height};
  place_axes(out, chart, y_label, footnote_scale);

  place_groups(out, chart, labels, slot_width);
  return out;
}

cv::Mat draw_bar_chart(const BarChart& chart) {
  const ChartLayout plan = layout(chart);
  cv::Mat image(plan.size, CV_8UC3, kWhite);
  // back to front: gridlines, bars, axes over the bars' feet, then everything drawn over the bars
  for (const cv::Rect& line : plan.gridlines) fill(image, line, kGridColor);
  for (const GroupGeometry& group : plan.groups)
    for (std::size_t s = 0; s < group.bars.size(); ++s) fill(image, group.bars[s].bar, chart.series[s].color);
  for (const cv::Rect& line : plan.axes) fill(image, line, kAxisColor);
  for (const Tick& tick : plan.ticks) draw_text(image, tick.text);

  for (const cv::Rect& dash : plan.reference_dashes) fill(image, dash, kReferenceColor);
  if (plan.reference_label) draw_text(image, *plan.reference_label);
  for (const GroupGeometry& group : plan.groups) {
    for (const BarGeometry& bar : group.bars) {
      fill(image, bar.whisker, kErrorColor);
      fill(image, bar.cap_high, kErrorColor);
      fill(image, bar.cap_low, kErrorColor);
      draw_text(image, bar.mark);
    }
    for (const TextItem& line : group.label) draw_text(image, line);
  }
  for (std::size_t s = 0; s < plan.legend.size(); ++s) {
    fill(image, plan.legend[s].swatch, chart.series[s].color);
    draw_text(image, plan.legend[s].name);
  }
  for (const auto& item : {plan.title, plan.y_label, plan.footnote})
    if (item) draw_text(image, *item);
  return image;
}

PanelLayout panel_layout(const std::string& title, const std::vector<Tile>& tiles, int scale) {
  if (tiles.empty()) throw std::invalid_argument("panel: no tiles");
  if (scale < 1) throw std::invalid_argument("panel: scale must be >= 1, got " + std::to_string(scale));
  int tallest = 0;
  bool any_caption = false;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const cv::Mat& image = tiles[i].image;
    const std::string which = "panel: tile " + std::to_string(i) + " (" + quoted(tiles[i].caption) + ") ";
    if (image.empty()) throw std::invalid_argument(which + "has an empty image");
    if (image.type() != CV_8UC1 && image.type() != CV_8UC3)
      throw std::invalid_argument(which + "must be 8-bit with 1 or 3 channels");
    tallest = std::max(tallest, image.rows);
    any_caption = any_caption || !tiles[i].caption.empty();
  }
  if (static_cast<long>(tallest) * scale > kMaxPanelSide)
    throw std::invalid_argument("panel: scaled tiles would be taller than " + std::to_string(kMaxPanelSide) + " px");
  const int image_height = tallest * scale;

  constexpr double kCaptionScale = 0.5;
  const Extent caption_extent = measure("Ag", kCaptionScale);
  const int caption_height = any_caption ? caption_extent.height + caption_extent.baseline + 12 : 0;
  PanelLayout out;
  std::vector<int> cell_widths;
  long row_width = 0;
  for (const Tile& tile : tiles) {
    const int factor = image_height / tile.image.rows;
    const int cell = std::max(tile.image.cols * factor, measure(tile.caption, kCaptionScale).width + 8);
    out.factors.push_back(factor);
    cell_widths.push_back(cell);
    row_width += cell + (cell_widths.size() > 1 ? kPanelGap : 0);
  }
  int title_height = 0;
  int width = static_cast<int>(std::min<long>(row_width, kMaxPanelSide + 1)) + 2 * kPanelPad;
  Extent title_extent;
  double title_scale = 0.7;
  if (!title.empty()) {
    title_extent = measure(title, title_scale, true);
    title_height = title_extent.height + title_extent.baseline + 14;
    width = std::max(width, title_extent.width + 2 * kPanelPad);
  }
  if (width > kMaxPanelSide)
    throw std::invalid_argument("panel: scaled tiles would be wider than " + std::to_string(kMaxPanelSide) + " px");
  out.size = {width, kPanelPad + title_height + caption_height + image_height + kPanelPad};
  if (!title.empty()) out.title = centred(title, title_scale, width / 2, kPanelPad + title_extent.height, true);

  // the row is centred when the title is wider than it
  int x = (width - static_cast<int>(row_width)) / 2;
  const int cell_top = kPanelPad + title_height;
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const cv::Mat& image = tiles[i].image;
    const int w = image.cols * out.factors[i], h = image.rows * out.factors[i];
    out.cells.emplace_back(x, cell_top, cell_widths[i], caption_height + image_height);
    out.images.emplace_back(x + (cell_widths[i] - w) / 2, cell_top + caption_height + (image_height - h) / 2, w, h);
    out.captions.push_back(
        centred(tiles[i].caption, kCaptionScale, x + cell_widths[i] / 2, cell_top + 4 + caption_extent.height));
    x += cell_widths[i] + kPanelGap;
  }
  return out;
}

cv::Mat draw_panel(const std::string& title, const std::vector<Tile>& tiles, int scale) {
  const PanelLayout plan = panel_layout(title, tiles, scale);
  cv::Mat panel(plan.size, CV_8UC3, kWhite);
  if (plan.title) draw_text(panel, *plan.title);
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    cv::Mat rgb = tiles[i].image;
    if (tiles[i].image.channels() == 1) {
      rgb = cv::Mat();
      cv::cvtColor(tiles[i].image, rgb, cv::COLOR_GRAY2RGB);
    }
    magnify(rgb, plan.factors[i], panel(plan.images[i]));
    draw_text(panel, plan.captions[i]);
  }
  return panel;
}

}  // namespace plga::results::figures
