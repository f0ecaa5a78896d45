#pragma once
// Keeps VTK quiet while it reads a file: what it would print goes into our error messages instead.
// Used by every VTK-based reader in viz. Not for concurrent use (VTK's output window is global).
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <string>

namespace ms::viz {

// Collects what VTK would print to the console, so it can go into the error message instead.
class CapturingOutputWindow : public vtkOutputWindow {
public:
  static CapturingOutputWindow* New();  // defined in vtk_output_capture.cpp
  vtkTypeMacro(CapturingOutputWindow, vtkOutputWindow)
  void DisplayText(const char* text) override {
    if (text != nullptr && captured.size() < 2000) captured += text;
  }
  std::string captured;
};

// For one read: installs the capturing window and mutes VTK's logger on stderr (VTK 9 logs errors
// there as well as to the window); both are restored afterwards. Not for concurrent use.
class OutputCapture {
public:
  OutputCapture() : previous_(vtkOutputWindow::GetInstance()), previousVerbosity_(vtkLogger::GetCurrentVerbosityCutoff()) {
    vtkOutputWindow::SetInstance(window_);
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
  ~OutputCapture() {
    vtkLogger::SetStderrVerbosity(previousVerbosity_);
    vtkOutputWindow::SetInstance(previous_);
  }
  OutputCapture(const OutputCapture&) = delete;
  OutputCapture& operator=(const OutputCapture&) = delete;
  std::string text() const { return window_->captured; }

private:
  vtkSmartPointer<vtkOutputWindow> previous_;
  vtkLogger::Verbosity previousVerbosity_;
  vtkNew<CapturingOutputWindow> window_;
};

// Counts the ErrorEvents and WarningEvents of a reader (observed events are not printed by VTK).
class ErrorObserver : public vtkCommand {
public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long, void* callData) override {
    ++errors;
    if (callData != nullptr && message.size() < 2000) message += static_cast<const char*>(callData);
  }
  int errors = 0;
  std::string message;
};

}  // namespace ms::viz
