// 3D Slicer markups JSON (.mrk.json), schema markups-schema-v1.0.3.json (Slicer/Slicer,
// Modules/Loadable/Markups/Resources/Schema): {"@schema": ..., "markups": [{"type": "Fiducial",
// "coordinateSystem": "LPS"|"RAS", "controlPoints": [{"label", "position": [x, y, z],
// "positionStatus": "defined"|"preview"|"undefined"|"missing"}]}]}.
// We read the file's single "Fiducial" markup. A control point is missing when its positionStatus is
// anything but "defined" (Slicer writes "position": "" then). LPS is kept, RAS converted to LPS
// (x, y negated); the schema's default is LPS. We write LPS, missing points as Slicer does.
#include <set>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/common/text_location.h"
#include "core/landmarks/landmark_io.h"
#include "core/landmarks/landmark_text.h"

namespace ms {

using namespace landmark_text;

namespace {

constexpr const char* kMarkupsSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
    "markups-schema-v1.0.3.json#";

// Slicer files nest about 5 levels; deeper input is refused before anything recurses over it.
constexpr int kMaxJsonDepth = 64;
struct TooDeep {};
bool rejectDeepNesting(int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
  if (depth > kMaxJsonDepth) throw TooDeep{};
  return true;
}

}  // namespace

LandmarkList landmark_text::parseMarkupsJson(const std::string& text, const std::filesystem::path& path) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text, rejectDeepNesting);
  } catch (const nlohmann::json::parse_error& e) {
    throw ParseError(path, lineAndColumnOfByte(text, e.byte > 0 ? e.byte - 1 : 0), "invalid JSON (" + std::string(e.what()) + ").");
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range 406 for a number like 1e999
    throw ParseError(path, "", "invalid JSON (" + std::string(e.what()) + ").");
  } catch (const TooDeep&) {
    throw ParseError(path, "", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels.");
  }
  if (!root.is_object() || !root.contains("markups") || !root["markups"].is_array())
    throw ParseError(path, "element /markups", "expected an object with a \"markups\" array.");
  int fiducialIndex = -1;
  const nlohmann::json& markups = root["markups"];
  for (size_t i = 0; i < markups.size(); ++i) {
    if (!markups[i].is_object()) continue;
    const auto type = markups[i].find("type");
    if (type == markups[i].end() || *type != "Fiducial") continue;
    if (fiducialIndex >= 0)
      throw ParseError(path, "element /markups/" + std::to_string(i),
                       "more than one Fiducial markup; one specimen's landmarks are one point list.");
    fiducialIndex = static_cast<int>(i);
  }
  if (fiducialIndex < 0) throw ParseError(path, "element /markups", "no markup of type \"Fiducial\".");
  const std::string base = "element /markups/" + std::to_string(fiducialIndex);
  const nlohmann::json& markup = markups[static_cast<size_t>(fiducialIndex)];
  const nlohmann::json system = markup.value("coordinateSystem", nlohmann::json("LPS"));
  if (!system.is_string() || (system != "LPS" && system != "RAS"))
    throw ParseError(path, base + "/coordinateSystem", "expected \"LPS\" or \"RAS\".");
  const bool ras = system == "RAS";
  LandmarkList landmarks;
  if (!markup.contains("controlPoints")) return landmarks;
  const nlohmann::json& points = markup["controlPoints"];
  if (!points.is_array()) throw ParseError(path, base + "/controlPoints", "expected an array.");
  std::set<std::string> seen;
  for (size_t i = 0; i < points.size(); ++i) {
    const std::string where = base + "/controlPoints/" + std::to_string(i);
    const nlohmann::json& point = points[i];
    if (!point.is_object()) throw ParseError(path, where, "expected an object.");
    if (!point.contains("label") || !point["label"].is_string() || point["label"].get<std::string>().empty())
      throw ParseError(path, where + "/label", "every control point needs a non-empty label (the landmark name).");
    NamedLandmark landmark;
    landmark.name = point["label"].get<std::string>();
    if (!seen.insert(landmark.name).second)
      throw ParseError(path, where + "/label", "landmark '" + landmark.name + "' appears twice.");
    const nlohmann::json status = point.value("positionStatus", nlohmann::json("defined"));
    if (!status.is_string() ||
        (status != "defined" && status != "preview" && status != "undefined" && status != "missing"))
      throw ParseError(path, where + "/positionStatus", "expected defined, preview, undefined or missing.");
    if (status == "defined") {
      const nlohmann::json position = point.value("position", nlohmann::json());
      if (!position.is_array() || position.size() != 3 || !position[0].is_number() || !position[1].is_number() ||
          !position[2].is_number())
        throw ParseError(path, where + "/position", "a defined control point needs a position of three numbers.");
      Vec3 p(position[0].get<double>(), position[1].get<double>(), position[2].get<double>());
      if (ras) p = Vec3(-p[0], -p[1], p[2]);
      landmark.position = p;
    }
    landmarks.push_back(landmark);
  }
  return landmarks;
}

LandmarkList readLandmarksMarkupsJson(const std::filesystem::path& path) { return parseMarkupsJson(readWholeFile(path), path); }

void writeLandmarksMarkupsJson(const std::filesystem::path& path, const LandmarkList& landmarks) {
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (size_t i = 0; i < landmarks.size(); ++i) {
    const NamedLandmark& landmark = landmarks[i];
    if (landmark.name.empty())
      throw InvalidInputError(path.string() + ": landmark " + std::to_string(i + 1) + " has an empty name.");
    nlohmann::ordered_json point;
    point["id"] = std::to_string(i + 1);
    point["label"] = landmark.name;
    if (landmark.position)
      point["position"] = {(*landmark.position)[0], (*landmark.position)[1], (*landmark.position)[2]};
    else
      point["position"] = "";
    point["positionStatus"] = landmark.position ? "defined" : "missing";
    points.push_back(point);
  }
  nlohmann::ordered_json markup;
  markup["type"] = "Fiducial";
  markup["coordinateSystem"] = "LPS";
  markup["coordinateUnits"] = "mm";
  markup["controlPoints"] = points;
  nlohmann::ordered_json root;
  root["@schema"] = kMarkupsSchema;
  root["markups"] = nlohmann::ordered_json::array({markup});
  writeTextFileAtomically(path, root.dump(4) + "\n");
}

}  // namespace ms
