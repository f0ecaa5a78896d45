#include "app/gui/task_status.h"

#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>

#include "app/gui/task_runner.h"

namespace ms::gui {

TaskStatus::TaskStatus(QStatusBar& bar, TaskRunner& tasks, QLabel* permanent)
    : QObject(&bar), bar_(bar), progress_(new QProgressBar), cancel_(new QPushButton(tr("Cancel"))) {
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(220);
  progress_->setTextVisible(false);
  progress_->hide();
  cancel_->hide();
  if (permanent != nullptr) bar.addPermanentWidget(permanent);
  bar.addPermanentWidget(progress_);
  bar.addPermanentWidget(cancel_);
  connect(cancel_, &QPushButton::clicked, &tasks, &TaskRunner::cancel);
  connect(&tasks, &TaskRunner::started, this, [this](const QString& title) {
    resultShown_ = false;
    bar_.showMessage(title);
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
  });
  connect(&tasks, &TaskRunner::progressed, this, [this](double fraction, const QString& stage) {
    progress_->setValue(static_cast<int>(fraction * 1000));
    bar_.showMessage(stage);
  });
  connect(&tasks, &TaskRunner::finished, this, [this] {
    if (!resultShown_) bar_.clearMessage();
    resultShown_ = false;
  });
  connect(&tasks, &TaskRunner::idle, this, [this] {
    progress_->hide();
    cancel_->hide();
  });
}

void TaskStatus::showMessage(const QString& message, int timeoutMs) {
  bar_.showMessage(message, timeoutMs);
  resultShown_ = true;
}

}  // namespace ms::gui
