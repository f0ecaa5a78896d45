#pragma once
// The 3D view: a native child window handed to the viz facade, which renders into it with its own
// OpenGL context. Qt input is forwarded to the facade's camera; no VTK event loop, no VTK headers.
#include <QTimer>
#include <QWidget>

#include "viz/render/scene_view.h"

namespace ms::gui {

class SceneWidget : public QWidget {
  Q_OBJECT
public:
  explicit SceneWidget(QWidget* parent = nullptr);
  ~SceneWidget() override;

  viz::SceneView& view() { return view_; }
  // Renders now (after scene or camera changes made through view()).
  void refresh();
  QPaintEngine* paintEngine() const override { return nullptr; }  // VTK paints, Qt must not
  QSize sizeHint() const override { return {900, 700}; }

signals:
  void renderFailed(const QString& message);

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

private:
  QSize devicePixels() const;
  bool ensureAttached();

  viz::SceneView view_;
  bool attachFailed_ = false;
  // A burst of wheel steps is a camera motion (large surfaces drawn as stand-ins) until the wheel
  // has rested this long; then the view is drawn whole.
  static constexpr int kWheelRestMilliseconds = 250;
  QTimer wheelRest_;
};

}  // namespace ms::gui
