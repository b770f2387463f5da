// The Conventions panel: the current rotation as code for another tool, in both frames, with
// Copy; and the convention detective on the current rotation. Expected numbers are worked out
// here (half angles of a quarter turn), not taken from the library's snippets.
#include "conventions_panel.hpp"

#include <rotlab/ui/rotation_model.hpp>

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>


#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace rotlab::ui {
namespace {

template <typename T>
T* child(QWidget* parent, const char* name) {
  T* w = parent->findChild<T*>(QString::fromLatin1(name));
  EXPECT_NE(w, nullptr) << name;
  return w;
}

void pick(QComboBox* box, const QString& text) {
  const int index = box->findText(text);
  ASSERT_GE(index, 0) << text.toStdString();
  box->setCurrentIndex(index);
}

std::string threeQuaternion(double x, double y, double z, double w) {
  char s[160];
  std::snprintf(s, sizeof s, "new THREE.Quaternion(%s, %s, %s, %s)", x == 0 ? "0" : "X", y == 0 ? "0" : "Y",
                z == 0 ? "0" : "Z", "W");
  std::string text(s);
  const auto put = [&](const char* placeholder, double value) {
    char number[40];
    std::snprintf(number, sizeof number, "%.16g", value);
    const auto at = text.find(placeholder);
    if (at != std::string::npos) text.replace(at, 1, number);
  };
  put("X", x);
  put("Y", y);
  put("Z", z);
  put("W", w);
  return text;
}

TEST(EditorsConventions, ShowsTheCurrentRotationAsCodeInBothFramesAndCopiesIt) {
  RotationModel model;
  ConventionsPanel panel(&model);
  panel.show();
  model.setAxisAngle(Vec3(0, 0, 1), std::numbers::pi / 2);  // a quarter turn about rotlab's z (up)
  pick(child<QComboBox>(&panel, "conventionsTool"), QStringLiteral("three.js"));
  const double s = std::sin(std::numbers::pi / 4), c = std::cos(std::numbers::pi / 4);
  auto* code = child<QPlainTextEdit>(&panel, "conventionsCode");
  EXPECT_NE(code->toPlainText().toStdString().find(threeQuaternion(0, 0, s, c)), std::string::npos)
      << code->toPlainText().toStdString();
  // In three.js's own world y is up: the same turn is about +y.
  pick(child<QComboBox>(&panel, "conventionsFrame"), QStringLiteral("tool's own world"));
  EXPECT_NE(code->toPlainText().toStdString().find(threeQuaternion(0, s, 0, c)), std::string::npos)
      << code->toPlainText().toStdString();
  EXPECT_TRUE(child<QLabel>(&panel, "conventionsSummary")->text().contains(QStringLiteral("y up")));

  // Follows the model while shown: a half turn about rotlab's x (the nose) is, in three.js's
  // world, about +z (its forward).
  model.setAxisAngle(Vec3(1, 0, 0), std::numbers::pi);
  EXPECT_NE(code->toPlainText().toStdString().find(threeQuaternion(0, 0, 1, std::cos(std::numbers::pi / 2))), std::string::npos)
      << code->toPlainText().toStdString();

  child<QPushButton>(&panel, "conventionsCopy")->click();
  EXPECT_EQ(QApplication::clipboard()->text(), code->toPlainText());
}

TEST(EditorsConventions, TheDetectiveNamesTheReadingOfTheCurrentRotation) {
  RotationModel model;
  ConventionsPanel panel(&model);
  panel.show();
  // 30 deg about x, then 20 about y, then 10 about z (fixed axes): q = qz qy qx.
  const double d = std::numbers::pi / 180;
  const Quaternion q = Quaternion::fromAxisAngle(Vec3(0, 0, 1), 10 * d) * Quaternion::fromAxisAngle(Vec3(0, 1, 0), 20 * d) *
                       Quaternion::fromAxisAngle(Vec3(1, 0, 0), 30 * d);
  model.setQuaternion(q);
  auto* angles = child<QLineEdit>(&panel, "conventionsAngles");
  angles->setText(QStringLiteral("30, 20, 10"));
  emit angles->returnPressed();
  const QString readings = child<QLabel>(&panel, "conventionsReadings")->text();
  EXPECT_TRUE(readings.contains(QStringLiteral("extrinsic xyz, degrees, angles as written, active"))) << readings.toStdString();
  EXPECT_TRUE(readings.contains(QStringLiteral("intrinsic ZYX, degrees, angles in reversed order"))) << readings.toStdString();

  angles->setText(QStringLiteral("30, 20"));
  emit angles->returnPressed();
  EXPECT_TRUE(child<QLabel>(&panel, "conventionsReadings")->text().contains(QStringLiteral("3 numbers")))
      << child<QLabel>(&panel, "conventionsReadings")->text().toStdString();
  EXPECT_FALSE(angles->toolTip().isEmpty());
}

}  // namespace
}  // namespace rotlab::ui
