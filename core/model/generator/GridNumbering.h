#pragma once
// Numbering of a rows x columns vertex grid tile by tile (tile x tile cells), so that neighbours
// on the surface are mostly neighbours in memory and the pose evaluator's blocks stream.

#include <algorithm>
#include <vector>

namespace mien::model
{

// index[r * columns + c] is the number of grid vertex (r, c), counting from `first`.
inline std::vector<int> tiledGridNumbering(int rows, int columns, int tile, int first)
{
  std::vector<int> index(static_cast<size_t>(rows) * static_cast<size_t>(columns));
  int next = first;
  for (int tr = 0; tr < rows; tr += tile)
  {
    for (int tc = 0; tc < columns; tc += tile)
    {
      for (int r = tr; r < std::min(rows, tr + tile); ++r)
      {
        for (int c = tc; c < std::min(columns, tc + tile); ++c)
        {
          index[static_cast<size_t>(r * columns + c)] = next++;
        }
      }
    }
  }
  return index;
}

} // namespace mien::model
