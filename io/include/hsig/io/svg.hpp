// SVG pictures of planning results — the map's cells in layers (occupied, unknown, inflated, a collapsed region, or
// projections of higher-dimensional grids), numbered obstacles and each homology class's path in its own colour with
// a legend — and plots of benchmark batches.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace hsig::io {

/// One class's path for the picture, in picture units (cell centres at x + 0.5, y + 0.5; y down).
struct SvgPath {
  std::vector<std::pair<double, double>> points;          ///< start to goal
  std::string label;                                      ///< the legend's text: rank, cost, sparse signature
  std::vector<std::pair<std::string, std::string>> data;  ///< data-* attributes of the legend entry (for tools)
  std::vector<bool> in_region;  ///< per point (optional): in the collapsed region; steps between two such points are
                                ///< drawn dashed
};

/// A layer of cells drawn in one fill: `cells` per cell of the picture's grid (row-major, width x height), non-zero
/// where drawn.  Layers are drawn in order.
struct SvgCellLayer {
  std::string name;                 ///< its legend entry ("" = none)
  std::string fill;                 ///< SVG colour
  double opacity = 1;               ///< fill opacity
  std::vector<std::uint8_t> cells;  ///< width x height flags
};

/// An obstacle's numbered marker (its index in every signature) at its skeleton point.
struct SvgMarker {
  double x = 0;            ///< picture units
  double y = 0;            ///< picture units
  std::size_t number = 0;  ///< the number shown
};

/// What a picture shows: a grid of cells (layers), line segments (roadmap edges), numbered obstacle markers, the
/// classes' paths, start and goal.  Picture units are cells (x right, y down); roadmaps map their coordinates in.
struct SvgScene {
  std::string title;                            ///< above the legend
  int width = 1;                                ///< extent in units
  int height = 1;                               ///< extent in units
  std::vector<SvgCellLayer> layers;             ///< cells, drawn first
  std::vector<std::array<double, 4>> segments;  ///< x1, y1, x2, y2: drawn thin and grey (roadmap edges)
  std::vector<std::array<double, 4>> skeleton;  ///< x1, y1, x2, y2: the skeleton's edges (projected), dark red
  std::vector<SvgMarker> markers;               ///< obstacles, numbered
  std::vector<SvgPath> paths;                   ///< classes in rank order
  std::pair<double, double> start{0, 0};        ///< picture units
  std::pair<double, double> goal{0, 0};         ///< picture units
  std::vector<std::string> notes;               ///< extra legend lines (units, projection, time colours)
};

/// How to draw it.
struct SvgOptions {
  bool crop = false;    ///< only the window the paths, start and goal use (with a margin)
  bool panels = false;  ///< also one small panel per class, the first class greyed beneath it
};

/// The SVG text: the picture scaled to about 800 px with line widths and markers in pixels whatever the map's size,
/// a legend beside it (per class its colour, rank, cost and sparse signature; per layer its fill), and with
/// `panels` the small multiples below.
std::string scene_svg(const SvgScene& scene, const SvgOptions& options = {});

/// The colour of class `rank` (1-based) in every picture: evenly spaced hues.
std::string class_colour(std::size_t rank);
/// The same colour as RGB bytes (for PLY and OBJ scenes).
std::array<std::uint8_t, 3> class_rgb(std::size_t rank);

/// One series of a plot: points (x, y) of one kind (say, one k), drawn as dots with their median per x joined.
struct PlotSeries {
  std::string label;                              ///< its legend entry
  std::vector<std::pair<double, double>> points;  ///< (x, y)
};

/// One panel: a quantity against the figure's shared x.
struct PlotPanel {
  std::string title;               ///< above the panel
  std::string y_label;             ///< beside the y axis
  bool log_y = true;               ///< decades on y (values <= 0 are drawn at the axis' floor)
  std::vector<PlotSeries> series;  ///< drawn in order, each in its colour
};

/// A figure of panels stacked over a shared x axis, as a benchmark report draws them: per series its points
/// (translucent) and the line through its medians per x, a legend, axes with ticks.
std::string plot_svg(const std::string& title, const std::string& x_label, const std::vector<PlotPanel>& panels);

/// `text` with XML's five special characters escaped, for SVG text and attributes.
std::string xml_escape(const std::string& text);

}  // namespace hsig::io
