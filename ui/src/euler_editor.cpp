#include "euler_editor.hpp"
#include "refresh_throttle.hpp"

#include "editor_support.hpp"
#include "history/gesture_bracket.hpp"
#include <rotlab/ui/rotation_model.hpp>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>

namespace rotlab::ui {

namespace {

constexpr int kSliderStepsPerDeg = 10;  // slider resolution: 0.1 deg

QString angleName(const EulerSequence& seq, int index) {
  static const char* const kOrdinal[] = {"1st", "2nd", "3rd"};
  const char axis = axisLetter(seq.axis(index));
  // Intrinsic sequences turn about the moving axes: z, x', z'' (primes count the moves).
  QString axis_name = seq.isIntrinsic() ? QString(QChar(axis).toUpper()) + QString(index, QChar('\''))
                                        : QString(QChar(axis));
  QString name = QStringLiteral("%1 about %2").arg(QString::fromLatin1(kOrdinal[index]), axis_name);
  // The lecture's named conventions get their names too.
  if (seq == cameraHeadPitchRollSequence()) {
    static const char* const kCamera[] = {"head", "pitch", "roll"};
    name += QStringLiteral(" (%1)").arg(QString::fromLatin1(kCamera[index]));
  } else if (seq == aircraftYawPitchRollSequence()) {
    static const char* const kAircraft[] = {"yaw", "pitch", "roll"};
    name += QStringLiteral(" (%1)").arg(QString::fromLatin1(kAircraft[index]));
  }
  return name;
}

}  // namespace

EulerEditor::EulerEditor(RotationModel* model, QWidget* parent) : QWidget(parent), model_(model) {
  auto* layout = new QVBoxLayout(this);
  sequence_box_ = new QComboBox(this);
  for (const EulerSequence& seq : EulerSequence::all())
    sequence_box_->addItem(QStringLiteral("%1 \u2014 %2").arg(QString::fromStdString(seq.name()),
                                                             QString::fromStdString(seq.description())),
                           QString::fromStdString(seq.name()));
  sequence_box_->setToolTip(
      tr("Euler sequence. UPPERCASE = intrinsic (about the moving body axes),\n"
         "lowercase = extrinsic (about the fixed world axes). Intrinsic ABC = extrinsic cba\n"
         "with the angles reversed."));
  layout->addWidget(sequence_box_);

  auto* grid = new QGridLayout();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    names_[k] = new QLabel(this);
    sliders_[k] = new QSlider(Qt::Horizontal, this);
    sliders_[k]->setRange(-180 * kSliderStepsPerDeg, 180 * kSliderStepsPerDeg);
    sliders_[k]->setSingleStep(kSliderStepsPerDeg);
    sliders_[k]->setPageStep(15 * kSliderStepsPerDeg);
    spins_[k] = makeDegreeSpinBox(-180.0, 180.0, this);
    spins_[k]->setWrapping(true);
    grid->addWidget(names_[k], i, 0);
    grid->addWidget(sliders_[k], i, 1);
    grid->addWidget(spins_[k], i, 2);
    connect(sliders_[k], &QSlider::valueChanged, this, [this, i](int v) { onSliderMoved(i, v); });
    GestureBracket::install(sliders_[k], model_, tr("Drag Euler angle %1").arg(i + 1));  // one undo step
    GestureBracket::install(spins_[k], model_, tr("Set Euler angle %1").arg(i + 1));      // a held arrow
    connect(spins_[k], &QDoubleSpinBox::valueChanged, this, [this, i](double v) { onSpinChanged(i, v); });
  }
  grid->setColumnStretch(1, 1);
  layout->addLayout(grid);

  lock_label_ = new QLabel(this);
  lock_label_->setWordWrap(true);
  // Room for the gimbal-lock note's three lines whatever it says now: the editor keeps its
  // height when the note appears.
  lock_label_->setMinimumHeight(3 * lock_label_->fontMetrics().lineSpacing());
  lock_label_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
  layout->addWidget(lock_label_);
  layout->addStretch(1);

  connect(sequence_box_, &QComboBox::currentIndexChanged, this, &EulerEditor::onSequenceChosen);
  connect(model_, &RotationModel::changed, throttledRefresh(model_, this, [this] { refresh(); }), &RefreshThrottle::request);
  refresh();
}

void EulerEditor::refresh() {
  const EulerSequence& seq = model_->sequence();
  {
    const QSignalBlocker blocker(sequence_box_);
    sequence_box_->setCurrentIndex(sequence_box_->findData(QString::fromStdString(seq.name())));
  }
  const EulerAnglesRad& angles_rad = model_->eulerAnglesRad();
  const bool hide = model_->hidesNumbers(RotationForm::Euler);
  const QString slider_tip = hide ? tr("The angle is %1; drag a ring in the Euler gimbals pane to turn it").arg(QLatin1String(kHiddenNote))
                                  : tr("Drag to turn; the other two angles stay as they are.");
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    names_[k]->setText(angleName(seq, i));
    // The slider shows the angle wrapped into its range; the spin box the exact value. While
    // the answer is hidden the slider is a number too (its handle reads the angle to a degree
    // or two): it rests at 0 and is disabled; the gimbal pane's rings still turn.
    const double shown_deg = wrapTo180(radToDeg(angles_rad[k]));
    {
      const QSignalBlocker blocker(sliders_[k]);
      sliders_[k]->setValue(hide ? 0 : static_cast<int>(std::lround(shown_deg * kSliderStepsPerDeg)));
    }
    sliders_[k]->setEnabled(!hide);
    if (sliders_[k]->toolTip() != slider_tip) sliders_[k]->setToolTip(slider_tip);
    setValueHidden(spins_[k], hide);
    if (!spins_[k]->hasFocus() || std::abs(spins_[k]->value() - shown_deg) > 1e-9) setSilently(spins_[k], shown_deg);
  }
  if (hide) {
    // The lock note would name the free angle.
    lock_label_->setText(tr("Euler angles %1").arg(hiddenNoteText()));
  } else if (model_->gimbalNearLock()) {
    const EulerSolution solution = model_->eulerSolution();
    lock_label_->setText(
        tr("<b style='color:#e07000'>Near gimbal lock</b>: middle angle within %1\u00b0 of singular; "
           "the 1st and 3rd turns share (almost) one axis.%2")
            .arg(radToDeg(model_->gimbalWarningBandRad()), 0, 'g', 3)
            .arg(solution.gimbal_lock ? QStringLiteral(" Locked: ") +
                                            QString::fromStdString(solution.freeCombinationText(2)) + "."
                                      : QString()));
  } else {
    lock_label_->setText(tr("Middle angle away from gimbal lock."));
  }
}

void EulerEditor::onSequenceChosen(int index) {
  if (index < 0) return;
  const QString name = sequence_box_->itemData(index).toString();
  model_->setSequence(EulerSequence::parse(name.toStdString()));
}

void EulerEditor::onSliderMoved(int index, int value_tenth_deg) {
  const double angle_deg = static_cast<double>(value_tenth_deg) / kSliderStepsPerDeg;
  model_->setEulerAngleRad(index, degToRad(angle_deg));  // always finite: an int slider
}

void EulerEditor::onSpinChanged(int index, double value_deg) {
  // The model refuses non-finite angles; never let its exception cross Qt's signal machinery.
  try {
    model_->setEulerAngleRad(index, degToRad(value_deg));
    markInvalid(spins_[static_cast<std::size_t>(index)], {});
  } catch (const InputError& e) {
    markInvalid(spins_[static_cast<std::size_t>(index)], QString::fromStdString(e.what()));
  }
}

}  // namespace rotlab::ui
