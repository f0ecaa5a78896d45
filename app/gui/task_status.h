#pragma once
// The status bar's side of the TaskRunner: the running job's title and stage as the message, a
// progress bar and Cancel while it runs. A message shown while a job runs (its result, e.g. a
// proposal's fit) stays when the job ends; only the job's own progress text is cleared.
#include <QObject>
#include <QString>

class QLabel;
class QProgressBar;
class QPushButton;
class QStatusBar;

namespace ms::gui {

class TaskRunner;

class TaskStatus : public QObject {
  Q_OBJECT
public:
  // Adds `permanent` (e.g. the mesh line), the progress bar and Cancel to `bar`.
  TaskStatus(QStatusBar& bar, TaskRunner& tasks, QLabel* permanent);
  void showMessage(const QString& message, int timeoutMs = 15000);

private:
  QStatusBar& bar_;
  QProgressBar* progress_;
  QPushButton* cancel_;
  bool resultShown_ = false;  // a message was shown since the job started: kept when it ends
};

}  // namespace ms::gui
