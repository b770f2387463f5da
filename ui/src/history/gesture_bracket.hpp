#pragma once
// GestureBracket: makes a mouse press .. release on a widget one undo step of the model (a
// slider dragged or held on its groove, a spin box's arrow held down), through
// RotationModel::beginGesture / endGesture. Keys and the wheel stay one step each.

#include <QObject>
#include <QPointer>
#include <QString>

class QWidget;

namespace rotlab::ui {

class RotationModel;

class GestureBracket : public QObject {
  Q_OBJECT

 public:
  /// Watches `widget`, which owns the bracket; `label` names the step ("Drag Euler angle 1").
  static GestureBracket* install(QWidget* widget, RotationModel* model, const QString& label);
  ~GestureBracket() override;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  GestureBracket(QWidget* widget, RotationModel* model, QString label);
  void open();
  void close();  // ends only the gesture this bracket began

  QPointer<RotationModel> model_;
  QString label_;
  bool open_ = false;
};

}  // namespace rotlab::ui
