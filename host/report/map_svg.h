// The workspace map as SVG (the paper's Figs. 1, 2 and 4): regions as cells or circles sized from
// the geometry, blocked cells, belts, labelled regions, each group's partial workspace tinted,
// start positions, and, given a timeline, every agent's motion path coloured by state and the
// request–reply links. x right, y down, as a grid map reads.
#pragma once

#include <string>

#include "host/report/timeline.h"
#include "host/scenario/scenario.h"

namespace couplet::report {

struct MapGeometry {
  double unit = 1.0;   // cell size, or the typical distance between neighbouring regions
  bool cells = false;  // regions tile a lattice (grid maps, 1 m depots): draw squares
  double min_x = 0.0, min_y = 0.0, max_x = 1.0, max_y = 1.0;  // drawn extent
};

[[nodiscard]] MapGeometry map_geometry(const scenario::Workspace& workspace);

// Drawing units per metre: a cell (or the typical spacing) becomes 40 units, so that font sizes
// are ordinary numbers (renderers hint tiny font sizes badly). map_svg draws the workspace
// scaled by it; scripts placing things on the map use the same.
[[nodiscard]] double map_scale(const scenario::Workspace& workspace);
[[nodiscard]] scenario::Workspace scaled_workspace(const scenario::Workspace& workspace,
                                                   double scale);

// Where agent i of n is drawn relative to its region's centre, so that paths and markers of
// agents sharing a corridor stay apart (in the geometry's units).
[[nodiscard]] Eigen::Vector2d agent_offset(const MapGeometry& geometry, std::size_t i,
                                           std::size_t n);

struct MapOptions {
  bool standalone = true;              // an .svg file: XML header, pixel size, a legend below
  const Timeline* timeline = nullptr;  // draw motion paths, marks and links from it
  // For the HTML page: the layers its script fills and animates (agent markers, paths, marks,
  // links) instead of the picture's paths, marks and links.
  bool replay = false;
};

[[nodiscard]] std::string map_svg(const scenario::Scenario& scenario, const MapOptions& options);

}  // namespace couplet::report
