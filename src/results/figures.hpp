#pragma once
// Charts for the results report: grouped bar charts with error bars and significance marks, and panels of
// images side by side. Pure drawing into 8-bit RGB images, byte-identical for identical input.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace plga::results::figures {

/// Colours are (r, g, b) in 0..255; every image here is CV_8UC3 in R, G, B channel order.
inline const cv::Scalar kWhite{255, 255, 255};
inline const cv::Scalar kErrorColor{40, 40, 40};  ///< error bars and their caps
inline const cv::Scalar kTextColor{25, 25, 25};
inline const cv::Scalar kAxisColor{60, 60, 60};
inline const cv::Scalar kGridColor{228, 228, 228};
inline const cv::Scalar kReferenceColor{110, 110, 110};

struct Series {
  std::string name;
  cv::Scalar color;  ///< (r, g, b), 0..255
};

struct Bar {
  double value = 0;     ///< in axis units; clamped into [y_min, y_max] when drawn
  double error = 0;     ///< half-length of the error bar (mean ± error), >= 0; 0 draws none
  bool present = true;  ///< an absent bar leaves a gap in its group
  std::string mark;     ///< drawn above the bar or its error bar, e.g. "*" or "**"
};

struct BarGroup {
  std::string label;
  std::vector<Bar> bars;  ///< one per series, in series order
};

struct BarChart {
  std::string title;
  std::string y_label;
  double y_min = 0, y_max = 1;  ///< axis range, y_min < y_max
  double y_tick = 0.2;          ///< gridline and tick spacing (ticks at multiples of it), > 0
  std::vector<Series> series;
  std::vector<BarGroup> groups;
  std::optional<double> reference_line;  ///< e.g. a threshold, drawn dashed across the plot if within range
  std::string reference_label;           ///< text right of the reference line's end
  std::string footnote;                  ///< one line under the chart
};

/// A piece of text (ASCII, Hershey fonts) at a pixel position: `origin` is the left end of the baseline, or for
/// vertical text (reading bottom to top) the top-left corner of its rotated box.
struct TextItem {
  std::string text;
  cv::Point origin;
  double scale = 0.5;  ///< Hershey font scale
  bool bold = false;   ///< the double-stroke duplex face instead of simplex
  bool vertical = false;
};

/// Where one bar is drawn, in pixels. All rectangles are half-open, like cv::Rect.
struct BarGeometry {
  cv::Rect bar;       ///< filled with the series colour; empty for an absent bar
  cv::Rect whisker;   ///< the vertical error line, top of the high cap to bottom of the low; empty if no error
  cv::Rect cap_high;  ///< horizontal caps at value + error and value - error
  cv::Rect cap_low;
  TextItem mark;  ///< empty text without a mark
};

struct GroupGeometry {
  cv::Rect slot;                  ///< the group's share of the plot width, full plot height
  std::vector<BarGeometry> bars;  ///< one per series
  std::vector<TextItem> label;    ///< one item per line, or one vertical item
};

struct Tick {
  double value = 0;
  int row = 0;  ///< image row of the gridline
  TextItem text;
};

struct LegendItem {
  cv::Rect swatch;
  TextItem name;
};

/// The whole pixel geometry of a bar chart; draw_bar_chart only paints what this says.
struct ChartLayout {
  cv::Size size;
  /// The data area. Row plot.y is y_max; the x axis is drawn on row plot.y + plot.height, which is y_min.
  /// Bars rise (or fall) from 0 clamped into the range, so from the axis when y_min >= 0.
  cv::Rect plot;
  std::vector<GroupGeometry> groups;
  std::vector<Tick> ticks;
  std::vector<cv::Rect> gridlines;  ///< one per tick above the x axis, across the plot
  std::vector<cv::Rect> axes;       ///< the y and x axis lines, tick marks, and a zero line if 0 is inside the range
  std::vector<LegendItem> legend;
  std::vector<cv::Rect> reference_dashes;  ///< empty without a reference line
  std::optional<TextItem> reference_label;
  std::optional<TextItem> title, y_label, footnote;
  double y_min = 0, y_max = 1;

  /// Image row of an axis value, clamped into the range (y_max gives plot.y).
  int row_of(double value) const;
};

/// Validates the chart and computes its layout. Throws std::invalid_argument for malformed input: a group
/// whose bar count differs from the series count, y_max <= y_min, y_tick <= 0 (or so small that the axis
/// would get more than 200 ticks), a non-finite range, value or error, or a negative error.
ChartLayout layout(const BarChart& chart);

/// Grouped bars with capped error bars, y axis with gridlines and numbers, group labels (wrapped onto two
/// lines, shrunk or turned vertical when long), legend above the plot, title and footnote, on white.
/// About 900-1400 x 500-550 pixels; the width grows with the number of bars. CV_8UC3, RGB.
cv::Mat draw_bar_chart(const BarChart& chart);

struct Tile {
  cv::Mat image;  ///< CV_8UC1 (grey, expanded to RGB) or CV_8UC3 (RGB)
  std::string caption;
};

struct PanelLayout {
  cv::Size size;
  std::optional<TextItem> title;
  std::vector<cv::Rect> cells;     ///< per tile: caption strip and image area, full panel height below the title
  std::vector<cv::Rect> images;    ///< per tile: where its scaled pixels land
  std::vector<int> factors;        ///< per tile: integer nearest-neighbour magnification
  std::vector<TextItem> captions;  ///< per tile, empty text for an empty caption
};

/// Validates the tiles and computes where they go. Each tile is magnified by the largest whole factor that
/// keeps it no taller than the tallest tile times `scale` (so the tallest gets exactly `scale`, and the
/// aspect ratio is kept), then centred in its cell with white letterboxing. Throws std::invalid_argument for
/// no tiles, an empty image, a type other than CV_8UC1 / CV_8UC3, or scale < 1.
PanelLayout panel_layout(const std::string& title, const std::vector<Tile>& tiles, int scale);

/// One row of tiles, each under its caption strip, with a title strip on top, on white. CV_8UC3, RGB.
cv::Mat draw_panel(const std::string& title, const std::vector<Tile>& tiles, int scale);

}  // namespace plga::results::figures
