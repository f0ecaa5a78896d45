#include "app/gui/recovery.h"

#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <nlohmann/json.hpp>

#include "app/gui/project_document.h"
#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/landmarks/landmark_template_io.h"

namespace ms::gui {
namespace {

const char* kFormat = "morphosphere-recovery";

const char* stateName(PointState state) {
  switch (state) {
    case PointState::Placed: return "placed";
    case PointState::Proposed: return "proposed";
    case PointState::Missing: return "missing";
  }
  return "missing";
}

bool processRunning(qint64 pid) {
  if (pid <= 0) return false;
  if (pid == QCoreApplication::applicationPid()) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

void readSettings(const nlohmann::json& json, ProjectSettings& settings, nlohmann::json& extra) {
  if (!json.is_object()) return;
  for (const auto& [key, value] : json.items()) {
    if (key == "sampling_level" && value.is_number_integer()) settings.samplingLevel = value.get<int>();
    else if (key == "kernel_width" && value.is_number()) settings.kernelWidth = value.get<double>();
    else if (key == "compare" && value.is_object()) {
      if (value.contains("from") && value["from"].is_string()) settings.compareFrom = value["from"].get<std::string>();
      if (value.contains("to") && value["to"].is_string()) settings.compareTo = value["to"].get<std::string>();
    } else if (key == "skip_invalid" && value.is_boolean()) settings.skipInvalid = value.get<bool>();
    else if (key != "sampling_level" && key != "kernel_width" && key != "compare" && key != "skip_invalid") extra[key] = value;
  }
}

}  // namespace

QString recoveryFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/recovery");
}

QString recoveryFileFor(const std::filesystem::path& projectFile) {
  const QByteArray key = projectFile.empty()
                             ? QByteArray("untitled-") + QByteArray::number(QCoreApplication::applicationPid())
                             : QByteArray::fromStdString(std::filesystem::absolute(projectFile).lexically_normal().string());
  return recoveryFolder() + QStringLiteral("/") +
         QString::fromLatin1(QCryptographicHash::hash(key, QCryptographicHash::Sha1).toHex().left(16)) +
         QStringLiteral(".recovery.json");
}

void writeRecovery(const QString& recoveryFile, const ProjectDocument& document) {
  const Project project = document.project();
  nlohmann::json root;
  root["format"] = kFormat;
  root["version"] = 1;
  root["pid"] = QCoreApplication::applicationPid();
  root["saved_at"] = QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
  root["project_file"] = project.file.string();
  root["landmarks"] = landmarkEntriesToJson(project.landmarks);
  root["landmark_directions"] = landmarkDirectionsToJson(project.landmarks);
  root["settings"] = projectToJson(project, project.file.parent_path())["settings"];
  nlohmann::json specimens = nlohmann::json::array();
  for (int i = 0; i < document.specimens().count(); ++i) {
    const Specimen& s = document.specimens().specimen(i);
    nlohmann::json points = nlohmann::json::array();
    for (const AnnotatedPoint& p : s.landmarks) {
      if (!p.present()) {
        points.push_back(nullptr);
        continue;
      }
      // Barycentric weights as shortest round-trip decimals: the recovered point is the very same.
      points.push_back({{"state", stateName(p.state)},
                        {"triangle", p.surface.triangle},
                        {"barycentric", {p.surface.barycentric.x(), p.surface.barycentric.y(), p.surface.barycentric.z()}}});
    }
    specimens.push_back({{"id", s.id},
                         {"group", s.group},
                         {"mesh", s.meshPath.string()},
                         {"landmarks", s.landmarkPath.string()},
                         {"landmarks_modified", s.landmarksModified},
                         {"points", points}});
  }
  root["specimens"] = specimens;
  QDir().mkpath(QFileInfo(recoveryFile).absolutePath());
  writeTextFileAtomically(recoveryFile.toStdString(), root.dump(1) + "\n");
}

Recovery readRecovery(const QString& recoveryFile) {
  const std::filesystem::path path = recoveryFile.toStdString();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(readWholeFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path, "JSON", std::string("not a readable recovery file (") + e.what() + ").");
  }
  if (!root.is_object() || root.value("format", "") != kFormat)
    throw ParseError(path, "\"format\"", "not a MorphoSphere recovery file.");
  Recovery result;
  result.recoveryFile = recoveryFile;
  try {
    result.ownerProcess = root.value("pid", qint64{0});
    result.savedAt = QString::fromStdString(root.value("saved_at", ""));
    result.project.file = root.value("project_file", "");
    std::vector<std::string> problems;
    readLandmarkEntries(root.value("landmarks", nlohmann::json::array()), result.project.landmarks, problems);
    readLandmarkDirections(root.value("landmark_directions", nlohmann::json::object()), result.project.landmarks, problems);
    if (!problems.empty()) throw ParseError(path, "\"landmarks\"", problems.front() + ".");
    readSettings(root.value("settings", nlohmann::json::object()), result.project.settings, result.project.extraSettings);
    for (const nlohmann::json& item : root.at("specimens")) {
      RecoveredSpecimen s;
      s.entry.id = item.at("id").get<std::string>();
      s.entry.group = item.value("group", "");
      s.entry.mesh = item.at("mesh").get<std::string>();
      s.entry.landmarks = item.value("landmarks", "");
      s.landmarksModified = item.value("landmarks_modified", false);
      for (const nlohmann::json& p : item.at("points")) {
        AnnotatedPoint point;
        if (!p.is_null()) {
          const std::string state = p.at("state").get<std::string>();
          point.state = state == "proposed" ? PointState::Proposed : PointState::Placed;
          point.surface.triangle = p.at("triangle").get<int>();
          const auto& b = p.at("barycentric");
          point.surface.barycentric = Eigen::Vector3d(b.at(0).get<double>(), b.at(1).get<double>(), b.at(2).get<double>());
          ++result.placedPoints;
        }
        s.points.push_back(point);
      }
      result.specimens.push_back(std::move(s));
    }
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path, "\"specimens\"", std::string("damaged recovery file (") + e.what() + ").");
  }
  return result;
}

std::vector<Recovery> pendingRecoveries() {
  std::vector<Recovery> result;
  const QDir folder(recoveryFolder());
  for (const QFileInfo& info : folder.entryInfoList({QStringLiteral("*.recovery.json")}, QDir::Files, QDir::Time)) {
    try {
      Recovery recovery = readRecovery(info.absoluteFilePath());
      if (!processRunning(recovery.ownerProcess)) result.push_back(std::move(recovery));
    } catch (const ms::Error&) {
      // A damaged file cannot be offered; it stays for inspection.
    }
  }
  return result;
}

AutosaveController::AutosaveController(ProjectDocument& document, QObject* parent)
    : QObject(parent), document_(document), file_(recoveryFileFor(document.file())) {
  timer_.setSingleShot(true);
  timer_.setInterval(2000);
  connect(&timer_, &QTimer::timeout, this, &AutosaveController::flush);
  connect(&document_, &ProjectDocument::contentChanged, this, [this] {
    if (enabled_ && !timer_.isActive()) timer_.start();
  });
  connect(&document_, &ProjectDocument::fileChanged, this, [this] {
    const QString file = recoveryFileFor(document_.file());
    if (file != file_) QFile::remove(file_);
    file_ = file;
    flush();
  });
}

AutosaveController::~AutosaveController() = default;

void AutosaveController::setEnabled(bool enabled) {
  enabled_ = enabled;
  if (!enabled_) discard();
}

void AutosaveController::flush() {
  timer_.stop();
  if (!enabled_) return;
  if (!document_.isModified()) {
    QFile::remove(file_);
    return;
  }
  try {
    writeRecovery(file_, document_);
  } catch (const ms::Error& e) {
    emit failed(QString::fromStdString(e.what()));
  }
}

void AutosaveController::discard() {
  timer_.stop();
  QFile::remove(file_);
}

}  // namespace ms::gui
