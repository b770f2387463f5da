#include "keyframe_panel.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include "keyframe_file.hpp"
#include <rotlab/ui/rotation_model.hpp>
#include "session/atomic_file.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace rotlab::ui {

namespace {

constexpr int kTimelineSteps = 1000;

QString methodLabel(InterpolationMethod method) {
  switch (method) {
    case InterpolationMethod::Slerp: return QObject::tr("slerp (great arc, constant speed)");
    case InterpolationMethod::Nlerp: return QObject::tr("nlerp (same arc, uneven speed)");
    case InterpolationMethod::EulerLerp: return QObject::tr("Euler-angle lerp");
    case InterpolationMethod::MatrixLerp: return QObject::tr("matrix lerp + re-orthonormalize (eq. (39))");
    case InterpolationMethod::Squad: return QObject::tr("SQUAD spline (smooth through keys)");
  }
  return {};
}

QString keyText(int index, const Rotation& key, bool hidden) {
  if (hidden)
    return QStringLiteral("%1:  %2\u00b0 about (%2, %2, %2)").arg(index + 1).arg(QLatin1String(kHiddenNumber));
  const AxisAngle aa = key.axisAngle();
  return QStringLiteral("%1:  %2\u00b0 about (%3, %4, %5)")
      .arg(index + 1)
      .arg(radToDeg(aa.angle_rad), 0, 'f', 1)
      .arg(aa.axis.x, 0, 'f', 3)
      .arg(aa.axis.y, 0, 'f', 3)
      .arg(aa.axis.z, 0, 'f', 3);
}

}  // namespace

KeyframePanel::KeyframePanel(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);

  file_label_ = new QLabel(this);
  file_label_->setObjectName(QStringLiteral("keyframeFileLabel"));
  file_label_->setToolTip(tr("The file these keyframes were loaded from or saved to"));
  file_label_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(file_label_);

  list_ = new QListWidget(this);
  list_->setToolTip(tr("Keyframes in order. Click: go to the key. Double-click: edit it as text."));
  list_->setMinimumHeight(90);
  layout->addWidget(list_, 1);

  auto* key_buttons = new QGridLayout();
  add_ = new QPushButton(tr("Add current"), this);
  add_->setToolTip(tr("Append the current rotation as a keyframe"));
  replace_ = new QPushButton(tr("Replace"), this);
  replace_->setToolTip(tr("Replace the selected keyframe by the current rotation"));
  remove_ = new QPushButton(tr("Delete"), this);
  remove_->setToolTip(tr("Delete the selected keyframe"));
  up_ = new QPushButton(tr("Up"), this);
  up_->setToolTip(tr("Move the selected keyframe earlier"));
  down_ = new QPushButton(tr("Down"), this);
  down_->setToolTip(tr("Move the selected keyframe later"));
  auto* demo = new QPushButton(tr("Demo"), this);
  demo->setToolTip(tr("Load a small demonstration animation (replaces the keyframes)"));
  key_buttons->addWidget(add_, 0, 0);
  key_buttons->addWidget(replace_, 0, 1);
  key_buttons->addWidget(remove_, 0, 2);
  key_buttons->addWidget(up_, 1, 0);
  key_buttons->addWidget(down_, 1, 1);
  key_buttons->addWidget(demo, 1, 2);
  layout->addLayout(key_buttons);

  auto* options = new QGridLayout();
  method_ = new QComboBox(this);
  for (InterpolationMethod m : kAllInterpolationMethods) method_->addItem(methodLabel(m), static_cast<int>(m));
  method_->setToolTip(tr("The method that drives the animation"));
  compare_all_ = new QCheckBox(tr("Compare all on the sphere"), this);
  compare_all_->setToolTip(tr("Draw the traces of every method at once, in distinct colours"));
  traced_axis_ = new QComboBox(this);
  traced_axis_->addItem(tr("nose x'"), static_cast<int>(Axis::X));
  traced_axis_->addItem(tr("wing y'"), static_cast<int>(Axis::Y));
  traced_axis_->addItem(tr("up z'"), static_cast<int>(Axis::Z));
  traced_axis_->setToolTip(tr("Which body axis the sphere traces"));
  options->addWidget(new QLabel(tr("Method"), this), 0, 0);
  options->addWidget(method_, 0, 1, 1, 2);
  options->addWidget(compare_all_, 1, 0, 1, 2);
  options->addWidget(traced_axis_, 1, 2);
  layout->addLayout(options);

  auto* transport = new QHBoxLayout();
  play_ = new QPushButton(tr("Play"), this);
  play_->setToolTip(tr("Play / pause the animation (Space)"));
  loop_ = new QCheckBox(tr("Loop"), this);
  speed_ = makeComponentSpinBox(0.05, 10.0, 2, this);
  speed_->setSuffix(tr(" keys/s"));
  speed_->setSingleStep(0.1);
  speed_->setToolTip(tr("Playback speed: keyframe intervals per second"));
  transport->addWidget(play_);
  transport->addWidget(loop_);
  transport->addWidget(speed_);
  layout->addLayout(transport);

  auto* time_row = new QHBoxLayout();
  timeline_ = new QSlider(Qt::Horizontal, this);
  timeline_->setRange(0, kTimelineSteps);
  timeline_->setToolTip(tr("Timeline: drag to scrub through the animation"));
  time_label_ = new QLabel(this);
  time_label_->setMinimumWidth(70);
  time_row->addWidget(timeline_, 1);
  time_row->addWidget(time_label_);
  layout->addLayout(time_row);

  auto* file_row = new QHBoxLayout();
  auto* save = new QPushButton(tr("Save\u2026"), this);
  save->setToolTip(tr("Save the keyframes as a JSON file"));
  auto* load = new QPushButton(tr("Load\u2026"), this);
  load->setToolTip(tr("Load keyframes from a JSON file"));
  auto* clear = new QPushButton(tr("Clear"), this);
  clear->setObjectName(QStringLiteral("clearKeyframesButton"));
  clear->setToolTip(tr("Remove every keyframe (asks first when they are not saved)"));
  file_row->addWidget(save);
  file_row->addWidget(load);
  file_row->addWidget(clear);
  layout->addLayout(file_row);

  connect(add_, &QPushButton::clicked, this, [this] {
    model_->addKeyframe();
    list_->setCurrentRow(list_->count() - 1);
  });
  connect(replace_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedRow(); row >= 0) model_->replaceKeyframe(row, model_->rotation());
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedRow(); row >= 0) model_->removeKeyframe(row);
  });
  connect(up_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedRow(); row > 0) {
      model_->moveKeyframe(row, row - 1);
      list_->setCurrentRow(row - 1);
    }
  });
  connect(down_, &QPushButton::clicked, this, [this] {
    if (const int row = selectedRow(); row >= 0 && row + 1 < list_->count()) {
      model_->moveKeyframe(row, row + 1);
      list_->setCurrentRow(row + 1);
    }
  });
  connect(demo, &QPushButton::clicked, this, &KeyframePanel::loadDemo);
  connect(list_, &QListWidget::itemClicked, this, [this](QListWidgetItem* item) {
    model_->pause();
    model_->goToKeyframe(list_->row(item));
  });
  connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) { editKey(list_->row(item)); });
  connect(method_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) model_->setMethod(static_cast<InterpolationMethod>(method_->itemData(index).toInt()));
  });
  connect(compare_all_, &QCheckBox::toggled, model_, &RotationModel::setCompareAll);
  connect(traced_axis_, &QComboBox::currentIndexChanged, this, [this](int index) {
    if (index >= 0) model_->setTracedBodyAxis(static_cast<Axis>(traced_axis_->itemData(index).toInt()));
  });
  connect(play_, &QPushButton::clicked, model_, &RotationModel::togglePlay);
  connect(loop_, &QCheckBox::toggled, model_, &RotationModel::setLooping);
  connect(speed_, &QDoubleSpinBox::valueChanged, this, [this](double v) {
    if (v > 0.0) model_->setSpeedSegmentsPerSecond(v);
  });
  connect(timeline_, &QSlider::valueChanged, this, [this](int v) {
    model_->pause();
    model_->setPlayheadU(model_->lastU() * static_cast<double>(v) / kTimelineSteps);
  });
  connect(save, &QPushButton::clicked, this, &KeyframePanel::saveWithDialog);
  connect(load, &QPushButton::clicked, this, &KeyframePanel::loadWithDialog);
  connect(clear, &QPushButton::clicked, this, &KeyframePanel::clearWithPrompt);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }), &RefreshThrottle::request);
  refresh();
}

int KeyframePanel::selectedRow() const { return list_->currentRow(); }

void KeyframePanel::refresh() {
  const auto& keys = model_->keyframes();
  const bool hide = model_->hidesNumbers(RotationForm::AxisAngle);
  if (list_->count() != static_cast<int>(keys.size())) {
    const int row = list_->currentRow();
    list_->clear();
    for (std::size_t i = 0; i < keys.size(); ++i) list_->addItem(keyText(static_cast<int>(i), keys[i], hide));
    list_->setCurrentRow(std::min(row, list_->count() - 1));
  } else {
    for (std::size_t i = 0; i < keys.size(); ++i) list_->item(static_cast<int>(i))->setText(keyText(static_cast<int>(i), keys[i], hide));
  }
  const bool has_selection = list_->currentRow() >= 0;
  replace_->setEnabled(has_selection);
  remove_->setEnabled(has_selection);
  up_->setEnabled(has_selection && list_->currentRow() > 0);
  down_->setEnabled(has_selection && list_->currentRow() + 1 < list_->count());

  {
    const QSignalBlocker b1(method_), b2(compare_all_), b3(loop_), b4(speed_), b5(timeline_), b6(traced_axis_);
    method_->setCurrentIndex(method_->findData(static_cast<int>(model_->method())));
    compare_all_->setChecked(model_->compareAll());
    traced_axis_->setCurrentIndex(traced_axis_->findData(static_cast<int>(model_->tracedBodyAxis())));
    loop_->setChecked(model_->looping());
    if (!speed_->hasFocus()) speed_->setValue(model_->speedSegmentsPerSecond());
    const double last = model_->lastU();
    timeline_->setEnabled(keys.size() >= 2);
    timeline_->setValue(last > 0.0 ? static_cast<int>(std::lround(model_->playheadU() / last * kTimelineSteps)) : 0);
  }
  play_->setEnabled(keys.size() >= 2);
  play_->setText(model_->isPlaying() ? tr("Pause") : tr("Play"));
  time_label_->setText(tr("u = %1 / %2").arg(model_->playheadU(), 0, 'f', 2).arg(model_->lastU(), 0, 'f', 0));

  const QString file = QString::fromStdString(model_->keyframeFilePath());
  const QString name = file.isEmpty() ? tr("not saved to a file") : QFileInfo(file).fileName();
  file_label_->setText(model_->keyframesModified() ? tr("Keys: %1 (modified)").arg(name) : tr("Keys: %1").arg(name));
  file_label_->setToolTip(file.isEmpty() ? tr("These keyframes are in no file yet (the session keeps them)") : file);
}

void KeyframePanel::editKey(int row) {
  if (row < 0 || row >= static_cast<int>(model_->keyframes().size())) return;
  FormatOptions options;
  options.precision = 8;
  const QString current =
      model_->hidesNumbers(RotationForm::AxisAngle)
          ? QString()
          : QString::fromStdString(formatRotation(model_->keyframes()[static_cast<std::size_t>(row)],
                                                  RotationForm::AxisAngle, std::nullopt, options));
  bool ok = false;
  const QString text = QInputDialog::getText(this, tr("Edit keyframe %1").arg(row + 1),
                                             tr("Rotation (text form, e.g. axis-angle 0,0,1 90):"), QLineEdit::Normal,
                                             current, &ok);
  if (!ok) return;
  try {
    model_->replaceKeyframe(row, parseRotation(text.toStdString()).rotation);
    emit statusMessage(tr("Keyframe %1 set to %2").arg(row + 1).arg(text));
  } catch (const InputError& e) {
    emit statusMessage(tr("Keyframe %1 unchanged: %2").arg(row + 1).arg(QString::fromStdString(e.what())));
  }
}

void KeyframePanel::loadDemo() {
  if (!confirmUnsavedKeyframes()) return;
  model_->pause();
  model_->beginGesture(tr("Load demo animation"));  // the keys and their file: one undo step
  model_->setKeyframes({Rotation::identity(), Rotation::fromAxisAngle(Vec3(0, 0, 1), degToRad(90.0)),
                        Rotation::fromAxisAngle(Vec3(1, 1, 0), degToRad(120.0)),
                        Rotation::fromEuler(EulerSequence::parse("ZYX"), {degToRad(-60.0), degToRad(30.0), degToRad(150.0)})});
  model_->markKeyframesSaved("");  // built in: nothing to save, it can be loaded again
  model_->endGesture();
  emit statusMessage(tr("Demo animation loaded: 4 keyframes. Press Space to play."));
}

void KeyframePanel::clearWithPrompt() {
  if (!confirmUnsavedKeyframes()) return;
  model_->pause();
  model_->beginGesture(tr("Clear keyframes"));
  model_->clearKeyframes();
  model_->markKeyframesSaved("");  // a new, empty set: a later save asks for a file
  model_->endGesture();
  emit statusMessage(tr("Keyframes cleared"));
}

bool KeyframePanel::confirmUnsavedKeyframes() {
  if (!model_->keyframesModified()) return true;
  const QString file = QString::fromStdString(model_->keyframeFilePath());
  const QString detail = file.isEmpty() ? tr("The %1 keyframes have not been saved to a file.").arg(model_->keyframes().size())
                                        : tr("The keyframes differ from %1.").arg(file);
  UnsavedChoice choice = UnsavedChoice::Cancel;
  if (prompt_) {
    choice = prompt_(detail);
  } else {
    QMessageBox box(QMessageBox::Question, tr("Unsaved keyframes"), tr("Save changes to the keyframes?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedKeyframesBox"));
    box.setInformativeText(detail);
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    const int answer = box.exec();
    choice = answer == QMessageBox::Save      ? UnsavedChoice::Save
             : answer == QMessageBox::Discard ? UnsavedChoice::Discard
                                              : UnsavedChoice::Cancel;
  }
  switch (choice) {
    case UnsavedChoice::Save: return file.isEmpty() ? saveWithDialog() : saveTo(file);
    case UnsavedChoice::Discard:
      model_->pause();
      model_->revertKeyframes();
      emit statusMessage(file.isEmpty() ? tr("Unsaved keyframes discarded")
                                        : tr("Keyframe changes discarded: back to %1").arg(file));
      return true;
    case UnsavedChoice::Cancel: return false;
  }
  return false;
}

bool KeyframePanel::saveTo(const QString& path) {
  try {
    KeyframeSet set;
    set.keys = model_->keyframes();
    set.sequence = model_->sequence();
    set.method = model_->method();
    // Not saveKeyframeFile (QSaveFile): it can take a short write for a success.
    writeFileAtomically(path, QByteArray::fromStdString(keyframeJson(set)));
    model_->markKeyframesSaved(QFileInfo(path).absoluteFilePath().toStdString());
    emit statusMessage(tr("Saved %1 keyframes to %2").arg(set.keys.size()).arg(path));
    return true;
  } catch (const std::exception& e) {
    emit statusMessage(tr("Not saved: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool KeyframePanel::loadFrom(const QString& path) {
  try {
    const KeyframeSet set = loadKeyframeFile(path);
    model_->pause();
    model_->beginGesture(tr("Load keyframes"));  // nothing below throws: the gesture ends
    if (set.sequence) model_->setSequence(*set.sequence);
    if (set.method) model_->setMethod(*set.method);
    model_->setKeyframes(set.keys);
    model_->markKeyframesSaved(QFileInfo(path).absoluteFilePath().toStdString());
    model_->endGesture();
    emit statusMessage(tr("Loaded %1 keyframes from %2").arg(set.keys.size()).arg(path));
    return true;
  } catch (const std::exception& e) {
    emit statusMessage(tr("Not loaded: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
}

bool KeyframePanel::saveWithDialog() {
  const QString current = QString::fromStdString(model_->keyframeFilePath());
  const QString path = QFileDialog::getSaveFileName(this, tr("Save keyframes"),
                                                    current.isEmpty() ? QStringLiteral("keyframes.json") : current,
                                                    tr("Keyframes (*.json)"));
  return !path.isEmpty() && saveTo(path);
}

bool KeyframePanel::loadWithDialog() {
  if (!confirmUnsavedKeyframes()) return false;
  const QString path = QFileDialog::getOpenFileName(this, tr("Load keyframes"), QString(), tr("Keyframes (*.json)"));
  return !path.isEmpty() && loadFrom(path);
}

}  // namespace rotlab::ui
