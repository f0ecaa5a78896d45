#include "app/gui/scene_widget.h"

#include <QMouseEvent>
#include <QResizeEvent>
#include <QWheelEvent>
#include <cmath>

#include "core/common/errors.h"

namespace ms::gui {
namespace {

std::optional<viz::MouseButton> buttonOf(Qt::MouseButton button) {
  switch (button) {
    case Qt::LeftButton: return viz::MouseButton::Left;
    case Qt::MiddleButton: return viz::MouseButton::Middle;
    case Qt::RightButton: return viz::MouseButton::Right;
    default: return std::nullopt;
  }
}

}  // namespace

SceneWidget::SceneWidget(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_NativeWindow);
  setAttribute(Qt::WA_PaintOnScreen);
  setAttribute(Qt::WA_NoSystemBackground);
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(320, 240);
  wheelRest_.setSingleShot(true);
  wheelRest_.setInterval(kWheelRestMilliseconds);
  connect(&wheelRest_, &QTimer::timeout, this, [this] {
    view_.setInteracting(false);
    refresh();
  });
}

SceneWidget::~SceneWidget() { view_.detachFromWindow(); }  // before Qt destroys the native window

QSize SceneWidget::devicePixels() const {
  const qreal ratio = devicePixelRatioF();
  return {static_cast<int>(std::lround(width() * ratio)), static_cast<int>(std::lround(height() * ratio))};
}

bool SceneWidget::ensureAttached() {
  if (view_.isAttached()) return true;
  if (attachFailed_ || !isVisible()) return false;
  try {
    const QSize size = devicePixels();
    view_.attachToNativeWindow(static_cast<std::uintptr_t>(winId()), size.width(), size.height());
  } catch (const ms::Error& e) {
    attachFailed_ = true;
    emit renderFailed(QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

void SceneWidget::refresh() {
  if (!ensureAttached()) return;
  const QSize size = devicePixels();  // the layout may have changed since the last resize event
  view_.setDevicePixelRatio(devicePixelRatioF());  // picks and projections in Qt's logical pixels
  view_.resizeWindow(size.width(), size.height());
  view_.render();
}

void SceneWidget::paintEvent(QPaintEvent* /*event*/) { refresh(); }

void SceneWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  const QSize size = devicePixels();
  view_.setDevicePixelRatio(devicePixelRatioF());
  view_.resizeWindow(size.width(), size.height());
  refresh();
}

void SceneWidget::mousePressEvent(QMouseEvent* event) {
  const auto button = buttonOf(event->button());
  if (!button) return;
  const QPointF p = event->position() * devicePixelRatioF();
  viz::KeyModifiers modifiers;
  modifiers.shift = event->modifiers().testFlag(Qt::ShiftModifier);
  modifiers.control = event->modifiers().testFlag(Qt::ControlModifier);
  view_.mousePress(*button, static_cast<int>(p.x()), static_cast<int>(p.y()), modifiers);
  event->accept();
}

void SceneWidget::mouseMoveEvent(QMouseEvent* event) {
  if (event->buttons() == Qt::NoButton) return;
  const QPointF p = event->position() * devicePixelRatioF();
  view_.mouseMove(static_cast<int>(p.x()), static_cast<int>(p.y()));
  refresh();
  event->accept();
}

void SceneWidget::mouseReleaseEvent(QMouseEvent* event) {
  const auto button = buttonOf(event->button());
  if (!button) return;
  const QPointF p = event->position() * devicePixelRatioF();
  view_.mouseRelease(*button, static_cast<int>(p.x()), static_cast<int>(p.y()));
  refresh();
  event->accept();
}

void SceneWidget::wheelEvent(QWheelEvent* event) {
  view_.setInteracting(true);
  wheelRest_.start();
  view_.wheel(event->angleDelta().y() / 120.0);  // one notch = 120 eighths of a degree
  refresh();
  event->accept();
}

}  // namespace ms::gui
