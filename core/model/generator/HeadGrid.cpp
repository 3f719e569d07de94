// The head's structured grid: row heights, the tiled numbering and the grid's points (see
// HeadGrid.h).
#include "model/generator/HeadGrid.h"

#include "model/generator/GridNumbering.h"

#include <algorithm>
#include <cmath>

namespace mien::model::detail
{
namespace
{

// The rows' heights, crown to the bust's cut; `mouthRow` is the one put exactly on the mouth
// line. `rows` rows are spread over the head down to y = -200 (where the neck used to be cut) and
// as many more as the bust below the neck takes at the same spacing, so the head's own rows are
// where they were before the bust.
std::vector<float> rowHeights(const HeadBuilder& h, int rows, int& mouthRow)
{
  // Heights: the crown's rows are spaced along its arc, the rest evenly; one row lies exactly on
  // the mouth line (the seam).
  std::vector<float> ys;
  const float lower = 40.0f - sections.back().y;
  // Rows are spread by a density that is higher over the face (brow to chin) than elsewhere, and
  // on the trapezius's slope to the shoulders, which falls little per row's height.
  const auto density = [&](float s, bool bust) {
    const float y = heightAtArc(s);
    return 1.0f + 1.6f * smoothstep(45.0f, 25.0f, y) * smoothstep(-135.0f, -115.0f, y) +
           (bust ? 1.4f * smoothstep(-160.0f, -175.0f, y) : 0.0f);
  };
  // And over the forehead up to near the hairline, as dense as over the face, for the lines it
  // folds into (Rig::wrinkles): rows 6 apart drew a groove 2 wide as a broad dent. The extra rows
  // there number a whole count, so every row below lies where it did without them.
  const auto forehead = [&](float s) {
    const float y = heightAtArc(s);
    return 1.6f * smoothstep(62.0f, 50.0f, y) * (1.0f - smoothstep(45.0f, 25.0f, y));
  };
  constexpr int samples = 4000;
  const float ds = (crownArc + lower) / samples;
  float head = 0.0f; // the old layout's total, to y = -200 without the bust's density
  float extra = 0.0f;
  for (int i = 0; i < samples; ++i)
  {
    const float s = (static_cast<float>(i) + 0.5f) * ds;
    head += heightAtArc(s) >= -200.0f ? density(s, false) * ds : 0.0f;
    extra += forehead(s) * ds;
  }
  const float spacing = head / static_cast<float>(rows + 1);
  const float wholeRows = std::max(1.0f, std::round(extra / spacing)) * spacing / extra;
  std::vector<float> cumulative{0.0f};
  for (int i = 0; i < samples; ++i)
  {
    const float s = (static_cast<float>(i) + 0.5f) * ds;
    cumulative.push_back(cumulative.back() + (density(s, true) + wholeRows * forehead(s)) * ds);
  }
  for (int r = 1; static_cast<float>(r) * spacing < cumulative.back() - 0.5f * spacing; ++r)
  {
    const float target = spacing * static_cast<float>(r);
    const size_t i =
      static_cast<size_t>(std::lower_bound(cumulative.begin(), cumulative.end(), target) - cumulative.begin());
    const float s0 = static_cast<float>(i - 1) * ds;
    const float f = (target - cumulative[i - 1]) / std::max(1e-6f, cumulative[i] - cumulative[i - 1]);
    ys.push_back(heightAtArc(s0 + f * ds));
  }
  rows = static_cast<int>(ys.size());
  mouthRow = 0;
  for (int r = 0; r < rows; ++r)
  {
    if (std::fabs(ys[static_cast<size_t>(r)] - h.mouthY_) < std::fabs(ys[static_cast<size_t>(mouthRow)] - h.mouthY_))
    {
      mouthRow = r;
    }
  }
  ys[static_cast<size_t>(mouthRow)] = h.mouthY_;
  return ys;
}

} // namespace

HeadGrid headGrid(const HeadBuilder& h, int triangles, std::vector<Eigen::Vector3f>& points)
{
  HeadGrid grid;
  // Rows from crown to neck and columns around: about `triangles` triangles in all.
  const int budget = std::max(500, triangles);
  grid.rows = std::max(12, static_cast<int>(std::sqrt(budget / 2.0 * 0.66)));
  grid.columns = std::max(16, budget / (2 * grid.rows));
  const std::vector<float> ys = rowHeights(h, grid.rows, grid.mouthRow);
  grid.rows = static_cast<int>(ys.size());
  const int rows = grid.rows;
  const int columns = grid.columns;
  // Grid vertices are numbered tile by tile, so that the pose evaluator streams through them.
  grid.index = tiledGridNumbering(rows, columns, 16, 1);
  points.resize(static_cast<size_t>(1 + rows * columns));
  points[0] = Eigen::Vector3f(0.0f, 114.0f, 0.0f);
  for (int r = 0; r < rows; ++r)
  {
    for (int c = 0; c < columns; ++c)
    {
      // Denser at the front: theta = 2π (u - a sin(2πu) / 2π), u in [-1/2, 1/2).
      const float u = static_cast<float>(c) / static_cast<float>(columns) - (c * 2 >= columns ? 1.0f : 0.0f);
      const float theta = 2 * pi * u - 0.55f * std::sin(2 * pi * u);
      points[static_cast<size_t>(grid(r, c))] = h.surface(ys[static_cast<size_t>(r)], theta);
    }
  }
  points.emplace_back(0.0f, sections.back().y - 4.0f, -8.0f);
  grid.bottom = static_cast<int>(points.size()) - 1;
  return grid;
}

} // namespace mien::model::detail
