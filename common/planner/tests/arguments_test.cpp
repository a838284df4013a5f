#include <gtest/gtest.h>

#include <cmath>

#include "common/planner/arguments.hpp"

namespace mf::planner {
namespace {

TEST(Arguments, GoalsComeOutInSI) {
  GoalArgs g;
  ASSERT_TRUE(parse_goal(split_words("x=10mm yaw=90deg z=6.5mm"), g).ok);
  EXPECT_DOUBLE_EQ(g.target[kX], 0.010);
  EXPECT_DOUBLE_EQ(g.target[kGamma], M_PI / 2);
  EXPECT_DOUBLE_EQ(g.target[kZ], 0.0065);
  EXPECT_TRUE(g.mask[kX] && g.mask[kGamma] && g.mask[kZ]);
  EXPECT_FALSE(g.mask[kY]);
}

TEST(Arguments, MistakesAreNamed) {
  GoalArgs g;
  EXPECT_EQ(parse_goal(split_words("x=10"), g).error, "'x=10': give a unit, x is a length (m, mm, um)");
  EXPECT_EQ(parse_goal(split_words("x=10deg"), g).error, "'x=10deg': x is a length (m, mm, um)");
  EXPECT_EQ(parse_goal(split_words("q=1mm"), g).error, "'q=1mm': unknown axis 'q' (x, y, z, roll, pitch, yaw)");
  EXPECT_EQ(parse_goal(split_words("x=ten"), g).error, "'x=ten': 'ten' is not a number");
  EXPECT_EQ(parse_goal(split_words("x=1mm x=2mm"), g).error, "'x=2mm': x is given twice");
  EXPECT_EQ(parse_goal(split_words("x=1furlong"), g).error, "'x=1furlong': unknown unit 'furlong'; x is a length (m, mm, um)");
  ShapeRequest s;
  EXPECT_EQ(parse_shape(split_words("circle w=1mm"), s).error, "'w=1mm': a circle takes a, cx, cy, loops, r, v");
  EXPECT_EQ(parse_shape(split_words("circle loops=1.5"), s).error, "'loops=1.5': loops must be a whole number of at least 1");
  EXPECT_EQ(parse_shape(split_words("hexagon"), s).error, "unknown shape 'hexagon' (circle, ellipse, figure8, rectangle, square)");
}

TEST(Arguments, Shapes) {
  ShapeRequest s;
  ASSERT_TRUE(parse_shape(split_words("figure8 rx=500mm ry=200mm v=300mm/s a=2500mm/s2 loops=3"), s).ok);
  EXPECT_EQ(s.kind, ShapeRequest::kFigureEight);
  EXPECT_DOUBLE_EQ(s.radius_x_m, 0.5);
  EXPECT_DOUBLE_EQ(s.speed_m_per_s, 0.3);
  EXPECT_DOUBLE_EQ(s.acceleration_m_per_s2, 2.5);
  EXPECT_EQ(s.loops, 3);
  ASSERT_TRUE(parse_shape(split_words("square side=-68mm"), s).ok);
  EXPECT_EQ(s.kind, ShapeRequest::kRectangle);
  EXPECT_DOUBLE_EQ(s.height_m, -0.068);
}

TEST(Arguments, AShapeTakesACentreAsBothCoordinates) {
  ShapeRequest s;
  ASSERT_TRUE(parse_shape(split_words("circle r=50mm cx=20mm cy=-30mm"), s).ok);
  EXPECT_TRUE(s.centred);
  EXPECT_DOUBLE_EQ(s.centre_m.y(), -0.03);
  EXPECT_EQ(parse_shape(split_words("circle r=50mm cx=20mm"), s).error, "a centre needs both cx and cy");
  ASSERT_TRUE(parse_shape(split_words("square side=40mm"), s).ok);
  EXPECT_FALSE(s.centred);
}

}  // namespace
}  // namespace mf::planner
