#pragma once
// Internal to the head generator (a detail, not model API): the structured grid. Rows from the
// crown to the neck (denser over the face, one exactly on the mouth line), columns around (denser
// at the front), numbered tile by tile; a vertex closes the crown and one the neck.

#include "model/generator/HeadShape.h"

#include <Eigen/Core>

#include <vector>

namespace mien::model::detail
{

struct HeadGrid
{
  int rows = 0;
  int columns = 0;
  int mouthRow = 0;       // the row on the mouth line: the seam
  int bottom = 0;         // the vertex closing the neck (vertex 0 closes the crown)
  std::vector<int> index; // tiledGridNumbering(rows, columns, ...)

  // The vertex at row r, column c (c taken round the head).
  int operator()(int r, int c) const
  {
    return index[static_cast<size_t>(r * columns + ((c % columns) + columns) % columns)];
  }
};

// About `triangles` triangles in all; the grid's vertices (and the two that close it) are
// written to `points`.
HeadGrid headGrid(const HeadBuilder& h, int triangles, std::vector<Eigen::Vector3f>& points);

} // namespace mien::model::detail
