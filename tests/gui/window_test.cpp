// The whole window: it opens, every pane draws real content, the aircraft moves with the
// rotation, the gimbal-lock highlight appears only near the singularity, the sphere shows one
// trace colour per compared method, and a pane matches its off-screen render (what
// `rotlab-gui --render` produces) within the reference-image threshold.
#include "gui_test_support.hpp"

#include "image_compare.hpp"
#include "keyframe_panel.hpp"
#include <rotlab/ui/main_window.hpp>
#include <rotlab/ui/pane_widget.hpp>
#include <rotlab/ui/rotation_model.hpp>
#include <rotlab/ui/session_keeper.hpp>
#include "scene_render.hpp"
#include "text_input.hpp"
#include "vtk_opengl_widget.hpp"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QDockWidget>
#include <QLineEdit>
#include <QFile>
#include <QKeyEvent>
#include <QMessageBox>
#include <QMouseEvent>
#include <QScreen>
#include <QThread>
#include <QWheelEvent>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <map>
#include <memory>

namespace rotlab::ui {
namespace {

using test::changedFraction;
using test::countHue;
using test::distinctColours;
using test::waitForFrame;
using test::waitUntil;

// Set ROTLAB_GUI_PNG_DIR to keep the grabbed pictures for a look.
void keep(const QImage& image, const QString& name) {
  const QString dir = qEnvironmentVariable("ROTLAB_GUI_PNG_DIR");
  if (!dir.isEmpty()) image.save(QDir(dir).filePath(name + ".png"));
}

class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = test::showWindow(&model_, QSize(1400, 900));
    ASSERT_TRUE(test::waitForEveryPane(*window_)) << "not every pane drew a frame";
  }

  QImage grab(Pane kind) {
    PaneWidget* pane = window_->pane(kind);
    EXPECT_TRUE(waitForFrame(pane->view()));
    return pane->grabImage();
  }

  RotationModel model_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(WindowTest, EveryPaneRendersRealContent) {
  model_.applyPreset(Preset::Eighty_deg_about_111);
  ASSERT_EQ(window_->panes().size(), 4u);
  for (PaneWidget* pane : window_->panes()) {
    const QImage image = grab(pane->kind());
    keep(image, "window_" + QString::fromStdString(keyword(pane->kind())));
    ASSERT_GE(image.width(), 150);
    ASSERT_GE(image.height(), 120);
    // A background (flat or gradient) gives a few dozen colours; shaded geometry, coloured
    // axes and text give hundreds.
    EXPECT_GT(distinctColours(image), 150u) << keyword(pane->kind());
  }
  // The axis pane draws the rotation axis in its magenta.
  EXPECT_GT(countHue(grab(Pane::Axis), kRotationAxisRgb, 8.0), 100);
}

TEST_F(WindowTest, AircraftMovesWhenTheRotationChanges) {
  model_.applyPreset(Preset::Identity);
  const QImage before = grab(Pane::Aircraft);
  model_.setAxisAngle(Vec3(0, 0, 1), degToRad(90.0));
  const QImage after = grab(Pane::Aircraft);
  keep(before, "aircraft_identity");
  keep(after, "aircraft_z90");
  EXPECT_GT(changedFraction(before, after), 0.01);
  // And back: the same picture again (the panes show the state, nothing accumulates).
  model_.applyPreset(Preset::Identity);
  EXPECT_LT(changedFraction(before, grab(Pane::Aircraft)), 0.001);
}

TEST_F(WindowTest, GimbalLockHighlightOnlyNearTheSingularity) {
  model_.setSequence(EulerSequence::parse("ZYX"));
  model_.setEulerAnglesRad({degToRad(30.0), degToRad(30.0), degToRad(20.0)});
  const long long free_px = countHue(grab(Pane::Gimbal), kGimbalLockHighlightRgb, 6.0, 0.7);
  model_.setEulerAnglesRad({degToRad(30.0), degToRad(90.0), degToRad(20.0)});
  const QImage locked = grab(Pane::Gimbal);
  keep(locked, "gimbal_locked");
  const long long locked_px = countHue(locked, kGimbalLockHighlightRgb, 6.0, 0.7);
  model_.setEulerAnglesRad({degToRad(30.0), degToRad(-90.0), degToRad(20.0)});
  const long long locked_minus_px = countHue(grab(Pane::Gimbal), kGimbalLockHighlightRgb, 6.0, 0.7);
  EXPECT_LT(free_px, 20);
  EXPECT_GT(locked_px, 300);
  EXPECT_GT(locked_minus_px, 300);
}

TEST_F(WindowTest, SphereShowsOneTraceColourPerComparedMethod) {
  window_->keyframePanel()->loadDemo();
  model_.setPlayheadU(2.5);
  model_.setMethod(InterpolationMethod::Slerp);
  model_.setCompareAll(false);
  const QImage one = grab(Pane::Sphere);
  model_.setCompareAll(true);
  const QImage all = grab(Pane::Sphere);
  keep(one, "sphere_slerp");
  keep(all, "sphere_all");
  for (InterpolationMethod m : kAllInterpolationMethods) {
    const long long with_all = countHue(all, methodColor(m), 8.0, 0.45);
    const long long with_one = countHue(one, methodColor(m), 8.0, 0.45);
    EXPECT_GT(with_all, 40) << methodName(m);
    if (m != InterpolationMethod::Slerp) {
      EXPECT_GT(with_all, 2 * with_one + 20) << methodName(m);
    }
  }
}

TEST_F(WindowTest, PaneMatchesItsOffscreenRender) {
  model_.setFromText("euler ZYX 30,20,10");
  for (PaneWidget* pane : window_->panes()) {
    pane->setHintVisible(false);  // the hint line is the window's, never an export's
    const QImage shown = grab(pane->kind());
    pane->setHintVisible(true);
    std::unique_ptr<Scene> scene = makeScene(pane->kind());
    scene->update(model_.viewState());
    copyCamera(pane->scene(), *scene);
    RenderOptions options;
    options.width_px = shown.width();
    options.height_px = shown.height();
    const QImage rendered = renderScenes({scene.get()}, options);
    keep(rendered, "offscreen_" + QString::fromStdString(keyword(pane->kind())));
    const ImageDifference diff = compareImages(shown, rendered);
    EXPECT_TRUE(diff.same_size);
    EXPECT_LE(diff.different_fraction, kDefaultMaxDifferentFraction) << keyword(pane->kind());
  }
}

TEST_F(WindowTest, SpaceShortcutPlaysAndPauses) {
  window_->keyframePanel()->loadDemo();
  ASSERT_TRUE(window_->playAction()->isEnabled());
  window_->playAction()->trigger();
  EXPECT_TRUE(model_.isPlaying());
  const double u0 = model_.playheadU();
  EXPECT_TRUE(waitUntil([&] { return model_.playheadU() > u0 + 0.05; }, 30000));  // the timer runs
  window_->playAction()->trigger();
  EXPECT_FALSE(model_.isPlaying());
  EXPECT_EQ(window_->playAction()->shortcut(), QKeySequence(Qt::Key_Space));

  // Qt fires a shortcut unless the focus widget claims the key through a ShortcutOverride
  // event. (Real key presses cannot be tested here: without a window manager, Xvfb never
  // activates the window.) The text line must claim Space, so typing "axis-angle 1,1,1 80"
  // works; a pane must not, so Space plays while the mouse is in a pane.
  QKeyEvent override_in_line(QEvent::ShortcutOverride, Qt::Key_Space, Qt::NoModifier, QStringLiteral(" "));
  override_in_line.ignore();
  QApplication::sendEvent(window_->textInput()->lineEdit(), &override_in_line);
  EXPECT_TRUE(override_in_line.isAccepted());
  QKeyEvent override_in_pane(QEvent::ShortcutOverride, Qt::Key_Space, Qt::NoModifier, QStringLiteral(" "));
  override_in_pane.ignore();
  QApplication::sendEvent(window_->pane(Pane::Aircraft)->view(), &override_in_pane);
  EXPECT_FALSE(override_in_pane.isAccepted());
}

TEST_F(WindowTest, UserModelLoadsAndBadFilesAreRefused) {
  QTemporaryDir dir;
  // A tetrahedron-ish wedge, nose +x: clearly not the built-in aircraft.
  const QString obj = dir.filePath("wedge.obj");
  {
    QFile f(obj);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("v 1 0 0\nv -1 0.8 0\nv -1 -0.8 0\nv -1 0 0.6\nf 1 2 3\nf 1 3 4\nf 1 4 2\nf 2 4 3\n");
  }
  const QImage builtin = grab(Pane::Aircraft);
  EXPECT_NO_THROW(window_->loadAircraftModel(obj));
  EXPECT_EQ(window_->model()->aircraftModelPath(), obj.toStdString());
  const QImage wedge = grab(Pane::Aircraft);
  keep(wedge, "aircraft_user_model");
  EXPECT_GT(changedFraction(builtin, wedge), 0.005);
  // A missing file: refused with a message, the wedge stays, nothing crashes.
  try {
    window_->loadAircraftModel(dir.filePath("missing.stl"));
    ADD_FAILURE() << "a missing model file was accepted";
  } catch (const rotlab::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.stl"), std::string::npos) << e.what();
  }
  EXPECT_EQ(window_->model()->aircraftModelPath(), obj.toStdString());
  EXPECT_LT(changedFraction(wedge, grab(Pane::Aircraft)), 0.001);
}

TEST_F(WindowTest, MouseTurnsAndZoomsTheViewAndResetRestoresIt) {
  model_.applyPreset(Preset::Eighty_deg_about_111);  // an axis, an arc, a circle to look at
  PaneWidget* pane = window_->pane(Pane::Axis);
  VtkOpenGLWidget* view = pane->view();
  const QImage start = grab(Pane::Axis);
  const QPointF centre(view->width() / 2.0, view->height() / 2.0);
  auto send_mouse = [&](QEvent::Type type, QPointF at, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, at, view->mapToGlobal(at), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(view, &event);
  };
  // A left drag: the trackball turns the camera.
  send_mouse(QEvent::MouseButtonPress, centre, Qt::LeftButton, Qt::LeftButton);
  for (int i = 1; i <= 10; ++i)
    send_mouse(QEvent::MouseMove, centre + QPointF(8.0 * i, 3.0 * i), Qt::NoButton, Qt::LeftButton);
  send_mouse(QEvent::MouseButtonRelease, centre + QPointF(80, 30), Qt::LeftButton, Qt::NoButton);
  const QImage turned = grab(Pane::Axis);
  EXPECT_GT(changedFraction(start, turned), 0.01);
  // The wheel zooms.
  QWheelEvent wheel(centre, view->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(view, &wheel);
  EXPECT_GT(changedFraction(turned, grab(Pane::Axis)), 0.01);
  // Reset view: the scene's default camera again.
  pane->resetCamera();
  EXPECT_LT(changedFraction(start, grab(Pane::Axis)), 0.002);
}

TEST_F(WindowTest, AClosedPaneCatchesUpWhenShownAgain) {
  auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("pane_axis"));
  ASSERT_NE(dock, nullptr);
  const QImage before = grab(Pane::Axis);
  dock->hide();
  QCoreApplication::processEvents();
  model_.setAxisAngle(Vec3(0, 1, 0), degToRad(130.0));  // while hidden
  dock->show();
  const QImage shown = grab(Pane::Axis);
  EXPECT_GT(changedFraction(before, shown), 0.01);
  std::unique_ptr<Scene> scene = makeScene(Pane::Axis);
  scene->update(model_.viewState());
  copyCamera(window_->pane(Pane::Axis)->scene(), *scene);
  const QImage expected = renderScenes({scene.get()}, {shown.width(), shown.height(), 1, false});
  EXPECT_LE(compareImages(shown, expected).different_fraction, kDefaultMaxDifferentFraction);
}

// The panes are native child windows: what the screen shows of a pane is what it draws, also
// once its dock floats as a window of its own and after it is docked again.
TEST_F(WindowTest, APaneShowsOnTheScreenDockedFloatingAndDockedAgain) {
  auto* dock = window_->findChild<QDockWidget*>(QStringLiteral("pane_sphere"));
  ASSERT_NE(dock, nullptr);
  VtkOpenGLWidget* view = window_->pane(Pane::Sphere)->view();
  // The screen under the view holds the pane's picture: many colours (an undrawn native
  // window is one flat colour), and nearly every pixel as the pane draws it.
  const auto screen_shows_the_pane = [&] {
    const QImage picture = view->grabStillFramebuffer();
    const QRect on_screen(view->mapToGlobal(QPoint(0, 0)) - view->screen()->geometry().topLeft(), view->size());
    const QImage screen = view->screen()->grabWindow(0, on_screen.x(), on_screen.y(), on_screen.width(), on_screen.height()).toImage();
    return screen.size() == picture.size() && distinctColours(screen) > 50u &&
           changedFraction(screen.convertToFormat(QImage::Format_RGB32), picture.convertToFormat(QImage::Format_RGB32)) < 0.2;
  };
  EXPECT_TRUE(waitUntil(screen_shows_the_pane, 10000)) << "docked";
  dock->setFloating(true);
  dock->move(40, 40);
  ASSERT_TRUE(waitUntil([&] { return dock->isVisible() && view->isVisible(); }));
  EXPECT_TRUE(waitUntil(screen_shows_the_pane, 10000)) << "floating";
  dock->setFloating(false);
  EXPECT_TRUE(waitUntil(screen_shows_the_pane, 10000)) << "docked again";
}

// The layout is remembered by the session (the SessionKeeper attached to the window), the one
// store of it: what the first window closes with, the next one opens with.
TEST(WindowLayout, IsRememberedAcrossSessions) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const QString session_path = dir.filePath(QStringLiteral("session.json"));
  {
    RotationModel model;
    session::SessionKeeper keeper(&model, session_path);
    keeper.restoreModel();  // nothing yet: the default layout
    MainWindow first(&model);
    keeper.attach(&first);
    first.show();
    auto* sphere = first.findChild<QDockWidget*>(QStringLiteral("pane_sphere"));
    ASSERT_NE(sphere, nullptr);
    sphere->hide();
    first.resize(1111, 777);
    ASSERT_TRUE(waitUntil([&] { return first.width() == 1111; }));
    first.close();  // the keeper writes the session
  }
  RotationModel model;
  session::SessionKeeper keeper(&model, session_path);
  keeper.restoreModel();
  MainWindow second(&model);
  keeper.attach(&second);
  second.show();
  QCoreApplication::processEvents();
  EXPECT_FALSE(second.findChild<QDockWidget*>(QStringLiteral("pane_sphere"))->isVisible());
  EXPECT_TRUE(second.findChild<QDockWidget*>(QStringLiteral("pane_aircraft"))->isVisible());
  EXPECT_EQ(second.width(), 1111);
}

// A pane repaints when its own picture changed, not for a setting only another pane shows
// (drawing a frame touches VTK's times itself, which must not count as a change).
TEST_F(WindowTest, OnlyThePanesWhosePictureChangedRepaint) {
  ASSERT_TRUE(test::waitUntilQuiet(*window_));
  std::map<Pane, long long> before;
  for (PaneWidget* p : window_->panes()) before[p->kind()] = p->view()->framesRendered();
  model_.setTracedBodyAxis(model_.tracedBodyAxis() == Axis::X ? Axis::Z : Axis::X);  // the sphere's trace
  ASSERT_TRUE(test::waitUntilQuiet(*window_));
  EXPECT_GT(window_->pane(Pane::Sphere)->view()->framesRendered(), before[Pane::Sphere]);
  for (Pane kind : {Pane::Aircraft, Pane::Gimbal, Pane::Axis})
    EXPECT_EQ(window_->pane(kind)->view()->framesRendered(), before[kind]) << keyword(kind) << " repainted";

  for (PaneWidget* p : window_->panes()) before[p->kind()] = p->view()->framesRendered();
  model_.applyPreset(Preset::Eighty_deg_about_111);  // every pane shows the rotation
  ASSERT_TRUE(test::waitUntilQuiet(*window_));
  for (PaneWidget* p : window_->panes())
    EXPECT_GT(p->view()->framesRendered(), before[p->kind()]) << keyword(p->kind()) << " did not repaint";
}

// Frames that follow each other quickly (playing, dragging) skip FXAA to stay smooth in
// software GL; once the motion stops a full-quality frame must come by itself, and an
// export must never be such a motion frame.
TEST_F(WindowTest, AfterMotionTheStillFrameComesByItselfAndExportsAreStill) {
  model_.applyPreset(Preset::Eighty_deg_about_111);
  PaneWidget* pane = window_->pane(Pane::Sphere);
  VtkOpenGLWidget* view = pane->view();
  ASSERT_TRUE(waitForFrame(view));
  QElapsedTimer pause;  // long enough that the next frame is not a motion frame
  pause.start();
  while (pause.elapsed() < 2 * VtkOpenGLWidget::kMotionFrameMs) QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  const QImage still = pane->grabImage();
  // A frame that starts within kMotionFrameMs of the previous one is a motion frame: two frames
  // back to back. A loaded machine may take longer than that for one frame, so try a few times;
  // a frame that comes out still is no failure, only a try that did not make motion.
  bool made_motion = false;
  for (int attempt = 0; attempt < 10 && !made_motion; ++attempt) {
    view->renderNow();
    view->renderNow();  // a motion frame on screen: a still one is due after it
    const QImage motion = view->grabFramebuffer();  // drawn as the next frame on screen would be
    made_motion = changedFraction(still, motion, 8) > 0.0005;
  }
  if (!made_motion) GTEST_SKIP() << "every frame took longer than " << VtkOpenGLWidget::kMotionFrameMs << " ms here: no motion frame to check";
  // The still frame comes by itself (kStillDelayMs after the motion); the deadline only bounds
  // a hang.
  const long long after_motion = view->framesRendered();
  EXPECT_TRUE(waitUntil([&] { return view->framesRendered() > after_motion; }, 60000))
      << "no full-quality frame followed the motion";
  view->renderNow();
  EXPECT_LT(changedFraction(still, pane->grabImage(), 8), 0.0005) << "an export got a motion frame";
}

}  // namespace
}  // namespace rotlab::ui
