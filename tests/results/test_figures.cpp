// Report figures checked on their pixels: bar heights, error bars, gaps, labels that do not collide, panels
// that put every tile where the layout says, and byte-identical output.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "results/figures.hpp"

namespace fig = plga::results::figures;

namespace {

// deliberately not symmetric in r and b, so a swapped channel order shows
const cv::Scalar kRed{200, 30, 90};
const cv::Scalar kTeal{20, 150, 160};

cv::Vec3b pixel(const cv::Scalar& color) {
  return {static_cast<uchar>(color[0]), static_cast<uchar>(color[1]), static_cast<uchar>(color[2])};
}

int count(const cv::Mat& image, const cv::Rect& rect, const cv::Scalar& color) {
  const cv::Rect clipped = rect & cv::Rect(0, 0, image.cols, image.rows);
  int n = 0;
  for (int y = clipped.y; y < clipped.y + clipped.height; ++y)
    for (int x = clipped.x; x < clipped.x + clipped.width; ++x) n += image.at<cv::Vec3b>(y, x) == pixel(color);
  return n;
}

// topmost row in the columns of `columns` (within the plot rows) holding exactly `color`, or -1
int topmost(const cv::Mat& image, const cv::Rect& columns, const cv::Rect& plot, const cv::Scalar& color) {
  for (int y = plot.y; y <= plot.y + plot.height; ++y)
    for (int x = columns.x; x < columns.x + columns.width; ++x)
      if (image.at<cv::Vec3b>(y, x) == pixel(color)) return y;
  return -1;
}

bool identical(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && a.isContinuous() && b.isContinuous() &&
         std::memcmp(a.data, b.data, a.total() * a.elemSize()) == 0;
}

fig::BarChart one_series(std::vector<double> values, double error = 0) {
  fig::BarChart chart;
  chart.title = "success";
  chart.y_label = "rate";
  chart.series = {{"PLGA", kRed}};
  for (std::size_t i = 0; i < values.size(); ++i)
    chart.groups.push_back({"group " + std::to_string(i), {{values[i], error, true, ""}}});
  return chart;
}

fig::BarChart full(int n_groups, int n_series, const std::string& label_stem) {
  fig::BarChart chart;
  chart.title = "Test success by scenario";
  chart.y_label = "success rate";
  chart.footnote = "* p < 0.05 (one-sided Welch, Holm)";
  chart.reference_line = 0.5;
  chart.reference_label = "chance";
  for (int s = 0; s < n_series; ++s)
    chart.series.push_back({"method " + std::to_string(s), cv::Scalar(40 * s + 10, 200 - 30 * s, 60 + 20 * s)});
  for (int g = 0; g < n_groups; ++g) {
    fig::BarGroup group{label_stem + std::to_string(g % 10), {}};
    for (int s = 0; s < n_series; ++s) group.bars.push_back({0.1 + 0.15 * ((g + s) % 6), 0.07, true, s ? "" : "**"});
    chart.groups.push_back(group);
  }
  return chart;
}

// horizontal extent of a text item as laid out
std::pair<int, int> span(const fig::TextItem& item) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(item.text, cv::FONT_HERSHEY_SIMPLEX, item.scale, 1, &baseline);
  const int width = item.vertical ? size.height + baseline + 2 : size.width;
  return {item.origin.x, item.origin.x + width};
}

}  // namespace

TEST_CASE("a taller value gives a taller bar of exactly the series colour", "[figures]") {
  const fig::BarChart chart = one_series({0.2, 0.8});
  const fig::ChartLayout layout = fig::layout(chart);
  const cv::Mat image = fig::draw_bar_chart(chart);
  REQUIRE(image.type() == CV_8UC3);
  REQUIRE(image.size() == layout.size);
  REQUIRE(layout.groups.size() == 2);

  const cv::Rect low = layout.groups[0].bars[0].bar, high = layout.groups[1].bars[0].bar;
  CHECK(high.y < low.y);
  CHECK(low.y == layout.row_of(0.2));
  CHECK(high.y == layout.row_of(0.8));
  // both stand on the x axis, which is y_min
  const int axis = layout.plot.y + layout.plot.height;
  CHECK(low.br().y == axis);
  CHECK(high.br().y == axis);
  CHECK(layout.row_of(1.0) == layout.plot.y);
  CHECK(layout.row_of(0.0) == axis);
  // 0.8 of the plot height, to the pixel
  CHECK(std::abs(high.height - 0.8 * layout.plot.height) <= 1.0);

  // filled with the colour, channel order (r, g, b) as given
  CHECK(count(image, low, kRed) == low.area());
  CHECK(count(image, high, kRed) == high.area());
  CHECK(image.at<cv::Vec3b>(high.y, high.x) == cv::Vec3b(200, 30, 90));
  // found on the pixels alone, too
  CHECK(topmost(image, low, layout.plot, kRed) == low.y);
  CHECK(topmost(image, high, layout.plot, kRed) == high.y);
  CHECK(image.at<cv::Vec3b>(high.y - 1, high.x + high.width / 2) != pixel(kRed));
  // the two bars sit in their own slots
  CHECK((layout.groups[0].slot & low) == low);
  CHECK((layout.groups[1].slot & high) == high);
  CHECK(low.br().x <= high.x);
}

TEST_CASE("values are clamped into the axis range, and a present zero stays visible", "[figures]") {
  const fig::ChartLayout layout = fig::layout(one_series({1.7, -0.4, 0.0}));
  const cv::Rect over = layout.groups[0].bars[0].bar, under = layout.groups[1].bars[0].bar;
  const cv::Rect zero = layout.groups[2].bars[0].bar;
  CHECK(over.y == layout.plot.y);
  CHECK(under.height == 2);
  CHECK(zero.height == 2);
  CHECK(zero.br().y == layout.plot.y + layout.plot.height);
}

TEST_CASE("error bars span mean ± error, capped, and reach above the bar", "[figures]") {
  const fig::BarChart chart = one_series({0.5, 0.3}, 0.1);
  const fig::ChartLayout layout = fig::layout(chart);
  const cv::Mat image = fig::draw_bar_chart(chart);
  const fig::BarGeometry& bar = layout.groups[0].bars[0];

  REQUIRE_FALSE(bar.whisker.empty());
  CHECK(bar.whisker.y < bar.bar.y);
  CHECK(bar.whisker.br().y > bar.bar.y);
  CHECK(std::abs(bar.cap_high.y + bar.cap_high.height / 2 - layout.row_of(0.6)) <= 1);
  CHECK(std::abs(bar.cap_low.y + bar.cap_low.height / 2 - layout.row_of(0.4)) <= 1);
  // centred on the bar, caps wider than the line and no wider than the bar
  CHECK(bar.whisker.x - bar.bar.x == bar.bar.br().x - bar.whisker.br().x);
  CHECK(bar.cap_high.x - bar.bar.x == bar.bar.br().x - bar.cap_high.br().x);
  CHECK(bar.cap_high.width > bar.whisker.width);
  CHECK(bar.cap_high.width <= bar.bar.width);

  CHECK(count(image, bar.whisker, fig::kErrorColor) == bar.whisker.area());
  CHECK(count(image, bar.cap_high, fig::kErrorColor) == bar.cap_high.area());
  CHECK(count(image, bar.cap_low, fig::kErrorColor) == bar.cap_low.area());
  // above the bar top the whisker is on white, so it is visible there
  const int above = bar.bar.y - 3;
  CHECK(image.at<cv::Vec3b>(above, bar.whisker.x) == pixel(fig::kErrorColor));
  CHECK(image.at<cv::Vec3b>(above, bar.bar.x) == pixel(fig::kWhite));
  // the bar is the series colour everywhere the error bar does not cross it
  int foreign = 0;
  for (int y = bar.bar.y; y < bar.bar.br().y; ++y)
    for (int x = bar.bar.x; x < bar.bar.br().x; ++x) {
      const cv::Point p(x, y);
      if (bar.whisker.contains(p) || bar.cap_low.contains(p) || bar.cap_high.contains(p)) continue;
      foreign += image.at<cv::Vec3b>(y, x) != pixel(kRed);
    }
  CHECK(foreign == 0);

  const fig::ChartLayout plain = fig::layout(one_series({0.5}));
  CHECK(plain.groups[0].bars[0].whisker.empty());
  CHECK(plain.groups[0].bars[0].cap_high.empty());
}

TEST_CASE("an absent bar leaves a gap with no series colour", "[figures]") {
  fig::BarChart chart;
  chart.series = {{"PLGA", kRed}, {"LGA", kTeal}};
  chart.groups = {{"ripe", {{0.6, 0.05, true, ""}, {0.4, 0.05, true, ""}}},
                  {"fragile", {{0.7, 0.05, true, ""}, {0.3, 0.05, false, "*"}}}};
  const fig::ChartLayout layout = fig::layout(chart);
  const cv::Mat image = fig::draw_bar_chart(chart);

  const fig::GroupGeometry& fragile = layout.groups[1];
  CHECK(fragile.bars[1].bar.empty());
  CHECK(fragile.bars[1].whisker.empty());
  CHECK(fragile.bars[1].mark.text.empty());
  CHECK(count(image, fragile.slot, kTeal) == 0);
  CHECK(count(image, fragile.slot, kRed) > 0);
  // the first group still has both, and the legend shows both colours
  CHECK(count(image, layout.groups[0].slot, kTeal) > 0);
  REQUIRE(layout.legend.size() == 2);
  CHECK(count(image, layout.legend[1].swatch, kTeal) == layout.legend[1].swatch.area());
  // the gap is where the bar would be: the present bar keeps its place
  CHECK(fragile.bars[0].bar.x - fragile.slot.x == layout.groups[0].bars[0].bar.x - layout.groups[0].slot.x);
}

TEST_CASE("marks sit above the error bar, inside the image", "[figures]") {
  fig::BarChart chart = one_series({0.95, 0.5}, 0.1);
  chart.groups[0].bars[0].mark = "**";
  const fig::ChartLayout layout = fig::layout(chart);
  const cv::Mat image = fig::draw_bar_chart(chart);
  const fig::BarGeometry& marked = layout.groups[0].bars[0];
  CHECK(marked.mark.text == "**");
  CHECK(marked.mark.origin.y < marked.whisker.y);
  CHECK(marked.mark.origin.y > 0);
  CHECK(layout.groups[1].bars[0].mark.text.empty());

  // dark pixels between the mark's baseline and the plot's headroom, over the bar only
  auto ink = [&](const fig::BarGeometry& bar) {
    int n = 0;
    const cv::Rect above(bar.bar.x - 4, marked.whisker.y - 22, bar.bar.width + 8, 20);
    for (int y = above.y; y < above.br().y; ++y)
      for (int x = above.x; x < above.br().x; ++x) n += image.at<cv::Vec3b>(y, x)[1] < 128;
    return n;
  };
  CHECK(ink(marked) > 0);
  CHECK(ink(layout.groups[1].bars[0]) == 0);
}

TEST_CASE("the axis, the reference line and the legend are where the layout puts them", "[figures]") {
  const fig::BarChart chart = full(9, 3, "scenario-");
  const fig::ChartLayout layout = fig::layout(chart);
  const cv::Mat image = fig::draw_bar_chart(chart);

  REQUIRE(layout.ticks.size() == 6);
  CHECK(layout.ticks.front().text.text == "0.0");
  CHECK(layout.ticks.back().text.text == "1.0");
  CHECK(layout.ticks.back().row == layout.plot.y);
  for (std::size_t i = 1; i < layout.ticks.size(); ++i) CHECK(layout.ticks[i].row < layout.ticks[i - 1].row);
  // gridlines show between the bars
  const fig::Tick& mid = layout.ticks[3];
  CHECK(image.at<cv::Vec3b>(mid.row, layout.plot.x + 1) == pixel(fig::kGridColor));

  REQUIRE_FALSE(layout.reference_dashes.empty());
  const cv::Rect dash = layout.reference_dashes.front();
  CHECK(std::abs(dash.y + dash.height / 2 - layout.row_of(0.5)) <= 1);
  CHECK(count(image, dash, fig::kReferenceColor) > 0);
  REQUIRE(layout.reference_label);
  CHECK(layout.reference_label->origin.x >= layout.plot.br().x);
  CHECK(span(*layout.reference_label).second <= layout.size.width);

  // legend and title above the headroom, so neither covers a bar or a mark
  REQUIRE(layout.legend.size() == 3);
  for (const fig::LegendItem& item : layout.legend) CHECK(item.swatch.br().y + 20 < layout.plot.y);
  for (std::size_t s = 0; s < 3; ++s)
    CHECK(count(image, layout.legend[s].swatch, chart.series[s].color) == layout.legend[s].swatch.area());
  for (const fig::GroupGeometry& group : layout.groups)
    for (const fig::BarGeometry& bar : group.bars)
      if (!bar.mark.text.empty()) CHECK(bar.mark.origin.y > layout.legend.front().swatch.br().y + 10);

  REQUIRE(layout.title);
  REQUIRE(layout.footnote);
  CHECK(layout.footnote->origin.y < layout.size.height);
  CHECK(layout.footnote->origin.y > layout.plot.br().y);
}

TEST_CASE("tick labels get as many decimals as the spacing needs", "[figures]") {
  fig::BarChart chart = one_series({1});
  chart.y_min = -0.5, chart.y_max = 0.75, chart.y_tick = 0.25;
  const fig::ChartLayout quarter = fig::layout(chart);
  REQUIRE(quarter.ticks.size() == 6);
  CHECK(quarter.ticks[0].text.text == "-0.50");
  CHECK(quarter.ticks[2].text.text == "0.00");
  CHECK(quarter.ticks[5].text.text == "0.75");

  chart.y_min = 0, chart.y_max = 100, chart.y_tick = 20;
  const fig::ChartLayout whole = fig::layout(chart);
  CHECK(whole.ticks.back().text.text == "100");
}

TEST_CASE("bars rise from zero when the range spans it", "[figures]") {
  fig::BarChart chart = one_series({0.5, -0.25});
  chart.y_min = -0.5, chart.y_max = 1.0, chart.y_tick = 0.5;
  const fig::ChartLayout layout = fig::layout(chart);
  const int zero = layout.row_of(0.0);
  CHECK(layout.groups[0].bars[0].bar.br().y == zero);
  CHECK(layout.groups[0].bars[0].bar.y == layout.row_of(0.5));
  CHECK(layout.groups[1].bars[0].bar.y == zero + 1);
  CHECK(std::abs(layout.groups[1].bars[0].bar.br().y - layout.row_of(-0.25)) <= 1);
  // a zero line across the plot, visible between the groups
  const cv::Mat image = fig::draw_bar_chart(chart);
  CHECK(image.at<cv::Vec3b>(zero, layout.plot.x + 2) == pixel(fig::kAxisColor));
  CHECK(image.at<cv::Vec3b>(zero, layout.groups[1].slot.x) == pixel(fig::kAxisColor));
}

TEST_CASE("charts stay in size and long labels do not collide", "[figures]") {
  const fig::ChartLayout small = fig::layout(full(2, 1, "ripe"));
  const fig::ChartLayout medium = fig::layout(full(9, 3, "preferred-dish"));
  const fig::ChartLayout large = fig::layout(full(12, 5, "object-to-avoid"));
  const fig::ChartLayout unbroken = fig::layout(full(12, 5, "colorsortingtask"));
  for (const fig::ChartLayout* layout : {&small, &medium, &large, &unbroken}) {
    CHECK(layout->size.width >= 900);
    CHECK(layout->size.width <= 1400);
    CHECK(layout->size.height >= 450);
    CHECK(layout->size.height <= 550);
    CHECK(layout->plot.height >= 250);
    // every label inside its own slot and the image, below the axis
    for (const fig::GroupGeometry& group : layout->groups) {
      REQUIRE_FALSE(group.label.empty());
      for (const fig::TextItem& line : group.label) {
        const auto [left, right] = span(line);
        CHECK(left >= group.slot.x);
        CHECK(right <= group.slot.br().x);
        CHECK(line.origin.y > layout->plot.br().y);
        CHECK(line.origin.y < layout->size.height);
        CHECK(line.scale >= 0.35);
      }
    }
    // every bar inside its slot, bars of a group side by side
    for (const fig::GroupGeometry& group : layout->groups)
      for (std::size_t s = 0; s < group.bars.size(); ++s) {
        CHECK((group.slot & group.bars[s].bar) == group.bars[s].bar);
        if (s > 0) CHECK(group.bars[s - 1].bar.br().x < group.bars[s].bar.x);
      }
  }
  CHECK(small.size.width < large.size.width);
  // a hyphenated name wraps rather than shrinks to nothing
  CHECK(medium.groups[0].label.size() <= 2);
  CHECK(medium.groups[0].label[0].scale >= 0.45);

  // names too long for any horizontal fit are turned, and still readable
  fig::BarChart crowded = full(20, 3, "averylongscenarioname");
  const fig::ChartLayout turned = fig::layout(crowded);
  REQUIRE(turned.groups[0].label.size() == 1);
  CHECK(turned.groups[0].label[0].vertical);
  CHECK(turned.groups[0].label[0].scale >= 0.4);
  const cv::Mat image = fig::draw_bar_chart(crowded);
  CHECK(image.size() == turned.size);
}

TEST_CASE("identical charts give byte-identical images", "[figures]") {
  const fig::BarChart chart = full(9, 3, "object-to-avoid");
  const cv::Mat a = fig::draw_bar_chart(chart), b = fig::draw_bar_chart(chart);
  CHECK(identical(a, b));
  fig::BarChart other = chart;
  other.groups[4].bars[1].value += 0.2;
  CHECK_FALSE(identical(a, fig::draw_bar_chart(other)));
}

TEST_CASE("malformed charts are refused with a reason", "[figures]") {
  fig::BarChart chart = one_series({0.5});
  chart.series.push_back({"LGA", kTeal});
  CHECK_THROWS_AS(fig::draw_bar_chart(chart), std::invalid_argument);
  CHECK_THROWS_WITH(fig::layout(chart), Catch::Contains("group 'group 0' has 1 bars but there are 2 series"));

  chart = one_series({0.5});
  chart.y_max = chart.y_min;
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("y_max (0) must be greater than y_min (0)"));
  chart.y_max = -1;
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("must be greater than y_min"));

  chart = one_series({0.5});
  chart.y_tick = 0;
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("y_tick must be positive"));
  chart.y_tick = -0.1;
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("y_tick must be positive"));
  chart.y_tick = 1e-6;
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("ticks"));

  chart = one_series({0.5}, -0.1);
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("error must be finite and >= 0"));
  chart = one_series({std::numeric_limits<double>::quiet_NaN()});
  CHECK_THROWS_WITH(fig::draw_bar_chart(chart), Catch::Contains("value must be finite"));
  // an absent bar's numbers are not looked at
  chart.groups[0].bars[0].present = false;
  CHECK_NOTHROW(fig::draw_bar_chart(chart));
}

TEST_CASE("a chart with nothing in it still draws its axes", "[figures]") {
  fig::BarChart empty;
  const cv::Mat image = fig::draw_bar_chart(empty);
  const fig::ChartLayout layout = fig::layout(empty);
  CHECK(image.size() == layout.size);
  CHECK(image.at<cv::Vec3b>(layout.plot.br().y, layout.plot.x + 10) == pixel(fig::kAxisColor));
}

TEST_CASE("panel tiles are magnified and placed where the layout says", "[figures]") {
  cv::Mat rgb(6, 8, CV_8UC3);
  for (int y = 0; y < rgb.rows; ++y)
    for (int x = 0; x < rgb.cols; ++x)
      rgb.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<std::uint8_t>(30 * x), static_cast<std::uint8_t>(40 * y), 7);
  cv::Mat grey(3, 5, CV_8UC1, cv::Scalar(77));
  grey.at<uchar>(1, 2) = 200;
  const std::vector<fig::Tile> tiles = {{rgb, "observation"}, {grey, "mask"}};
  const int scale = 3;

  const fig::PanelLayout layout = fig::panel_layout("seed 0", tiles, scale);
  const cv::Mat panel = fig::draw_panel("seed 0", tiles, scale);
  REQUIRE(panel.type() == CV_8UC3);
  REQUIRE(panel.size() == layout.size);
  REQUIRE(layout.images.size() == 2);

  // the tallest tile gets the scale; the other the whole factor that keeps it no taller
  CHECK(layout.factors == std::vector<int>{3, 6});
  CHECK(layout.images[0].size() == cv::Size(24, 18));
  CHECK(layout.images[1].size() == cv::Size(30, 18));

  // cells side by side with equal gaps and margins; the sizes add up
  const cv::Rect& a = layout.cells[0];
  const cv::Rect& b = layout.cells[1];
  CHECK(a.y == b.y);
  CHECK(a.height == b.height);
  CHECK(b.x > a.br().x);
  CHECK(panel.cols == b.br().x + a.x);
  CHECK(panel.rows - a.br().y == a.x);
  CHECK(a.y > a.x);  // the title strip
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK((layout.cells[i] & layout.images[i]) == layout.images[i]);
    CHECK(layout.images[i].br().y == layout.cells[i].br().y);
    CHECK(layout.captions[i].origin.y < layout.images[i].y);
  }

  // every output pixel is its source pixel
  int wrong = 0;
  for (int y = 0; y < 18; ++y)
    for (int x = 0; x < 24; ++x)
      wrong += panel.at<cv::Vec3b>(layout.images[0].y + y, layout.images[0].x + x) != rgb.at<cv::Vec3b>(y / 3, x / 3);
  CHECK(wrong == 0);
  // grey expands to three equal channels
  const cv::Point g = layout.images[1].tl();
  CHECK(panel.at<cv::Vec3b>(g.y, g.x) == cv::Vec3b(77, 77, 77));
  CHECK(panel.at<cv::Vec3b>(g.y + 6 * 1 + 2, g.x + 6 * 2 + 3) == cv::Vec3b(200, 200, 200));
  CHECK(panel.at<cv::Vec3b>(g.y + 17, g.x + 29) == cv::Vec3b(77, 77, 77));
  // white around the images
  CHECK(panel.at<cv::Vec3b>(g.y, g.x - 1) == pixel(fig::kWhite));
  CHECK(panel.at<cv::Vec3b>(layout.images[0].y, layout.images[0].br().x) == pixel(fig::kWhite));

  CHECK(identical(panel, fig::draw_panel("seed 0", tiles, scale)));
}

TEST_CASE("a panel letterboxes a tile that no whole factor brings to full height", "[figures]") {
  const std::vector<fig::Tile> tiles = {{cv::Mat(25, 10, CV_8UC3, kTeal), "tall"},
                                        {cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), "short"}};
  const fig::PanelLayout layout = fig::panel_layout("", tiles, 1);
  const cv::Mat panel = fig::draw_panel("", tiles, 1);
  CHECK(layout.factors == std::vector<int>{1, 2});
  CHECK(layout.images[1].height == 20);
  CHECK(layout.images[1].y - layout.images[0].y == 2);
  CHECK(panel.at<cv::Vec3b>(layout.images[1].y - 1, layout.images[1].x) == pixel(fig::kWhite));
  CHECK(panel.at<cv::Vec3b>(layout.images[1].y, layout.images[1].x) == cv::Vec3b(0, 0, 0));
  CHECK(count(panel, layout.images[0], kTeal) == layout.images[0].area());
  // no title strip without a title; a caption wider than its tile widens the cell, not the image
  CHECK(layout.cells[0].y == layout.cells[0].x);
  CHECK(layout.cells[0].width > layout.images[0].width);
  CHECK(layout.images[0].width == 10);
}

TEST_CASE("malformed panels are refused with a reason", "[figures]") {
  const cv::Mat ok(4, 4, CV_8UC3, kTeal);
  CHECK_THROWS_WITH(fig::draw_panel("t", {{ok, "a"}, {cv::Mat(), "b"}}, 2),
                    Catch::Contains("tile 1 ('b') has an empty image"));
  CHECK_THROWS_WITH(fig::draw_panel("t", {{ok, "a"}}, 0), Catch::Contains("scale must be >= 1"));
  CHECK_THROWS_WITH(fig::draw_panel("t", {{cv::Mat(4, 4, CV_16UC1), "deep"}}, 1),
                    Catch::Contains("8-bit with 1 or 3 channels"));
  CHECK_THROWS_WITH(fig::draw_panel("t", {}, 1), Catch::Contains("no tiles"));
  CHECK_THROWS_AS(fig::panel_layout("t", {{ok, "a"}}, 100000), std::invalid_argument);
}
