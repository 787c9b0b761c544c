// The part of the viewport the panels leave to the 3D view (app/ui/panels.h): the camera frames
// the actors there, so it must leave out every panel that is shown.
#include <gtest/gtest.h>

#include "app/ui/blend.h"
#include "app/ui/panels.h"

namespace kosei {
namespace {

TEST(FreeViewRegion, LeavesOutTheBlendPanelWhenShown) {
  ViewOptions view;
  view.show_blend_panel = false;
  const ScreenRegion without = free_view_region(view, 1280, 720);
  EXPECT_FLOAT_EQ(without.hi.x, 1.0f);
  view.show_blend_panel = true;
  const ScreenRegion with = free_view_region(view, 1280, 720);
  // The panel's right edge is 12 px from the window's; the free part ends 12 px left of it.
  const float panel_left_px = 1280.0f - blend_panel_width(1280.0f) - 2.0f * 12.0f;
  EXPECT_NEAR(with.hi.x, 2.0f * panel_left_px / 1280.0f - 1.0f, 1e-5f);
  EXPECT_GT(with.hi.x, with.lo.x);
  EXPECT_EQ(with.lo.x, without.lo.x);  // the left and bottom panels are unaffected
  EXPECT_EQ(with.lo.y, without.lo.y);
  EXPECT_EQ(with.hi.y, without.hi.y);
}

TEST(FreeViewRegion, NeverInvertsOnATinyWindow) {
  ViewOptions view;
  view.show_blend_panel = true;
  const ScreenRegion r = free_view_region(view, 400, 300);
  EXPECT_GT(r.hi.x - r.lo.x, 0.2f);  // the camera still gets a region to frame
}

}  // namespace
}  // namespace kosei
