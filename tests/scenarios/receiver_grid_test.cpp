#include <gtest/gtest.h>

#include <stdexcept>

#include "scenarios/scenario.h"

namespace lblcheck {
namespace {

TEST(ReceiverGrid, EdgeInclusiveGridReachesBothEdges) {
  ReceiverGrid g;
  g.x0_m = 0;
  g.x1_m = 100;
  g.y0_m = -10;
  g.y1_m = 10;
  g.nx = 3;
  g.ny = 2;
  g.depth_m = 7;
  g.cell_centred = false;
  ASSERT_EQ(g.size(), 6);
  EXPECT_EQ(g.point(0), Vec3(0, -10, 7));
  EXPECT_EQ(g.point(1), Vec3(0, 10, 7));
  EXPECT_EQ(g.point(2), Vec3(50, -10, 7));
  EXPECT_EQ(g.point(5), Vec3(100, 10, 7));
}

TEST(ReceiverGrid, SinglePointSitsInTheMiddleEitherWay) {
  ReceiverGrid g;
  g.nx = 1;
  g.ny = 1;
  g.cell_centred = false;
  EXPECT_EQ(g.point(0), Vec3(50, 50, 10));
  g.cell_centred = true;
  EXPECT_EQ(g.point(0), Vec3(50, 50, 10));
}

TEST(ReceiverGrid, NumbersColumnWise) {
  ReceiverGrid g;  // 10 x 8 cell-centred over 100 x 100
  for (int ix = 0; ix < g.nx; ++ix) {
    for (int iy = 0; iy < g.ny; ++iy) {
      const Vec3 p = g.point(ix * g.ny + iy);
      EXPECT_DOUBLE_EQ(p.x(), 5.0 + 10.0 * ix);
      EXPECT_DOUBLE_EQ(p.y(), 6.25 + 12.5 * iy);
    }
  }
}

TEST(ReceiverGrid, IndexOutsideTheGridThrowsInsteadOfReadingGarbage) {
  ReceiverGrid g;
  EXPECT_THROW(g.point(-1), std::out_of_range);
  EXPECT_THROW(g.point(80), std::out_of_range);
  g.nx = 0;
  EXPECT_THROW(g.point(0), std::out_of_range);
}

}  // namespace
}  // namespace lblcheck
