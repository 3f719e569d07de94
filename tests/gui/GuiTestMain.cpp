// main() for the workstation's GoogleTest suites: the surface format VTK needs, settings kept
// out of the user's own (QStandardPaths test mode), then a QApplication around the tests.

#include "gui/ViewportWidget.h"

#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>
#include <QSurfaceFormat>

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  // Listing the tests happens at build time, where there may be no display: no QApplication.
  if (::testing::GTEST_FLAG(list_tests))
  {
    return RUN_ALL_TESTS();
  }
  QSurfaceFormat::setDefaultFormat(mien::gui::ViewportWidget::vtkSurfaceFormat());
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName("MienTests");
  QApplication::setApplicationName("MienTests");
  QApplication application(argc, argv);
  return RUN_ALL_TESTS();
}
