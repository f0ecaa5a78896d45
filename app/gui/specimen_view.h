#pragma once
// What the window shows of the current specimen: its surface in the 3D view (edges, colour field),
// its check report and the status bar's mesh line, redrawn when the selection or the specimen
// changes. A new specimen starts in a raised lateral view of its canonical pose (viz/views/view_pose.h:
// the template's midplane landmarks where it has three, else the principal axes): from the left
// as the figures, turned towards superior and anterior so that no landmark sits on the outline.
#include <QObject>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/io/mesh_io.h"
#include "core/mesh/triangle_mesh.h"
#include "viz/render/scene_view.h"

class QLabel;
class QTextBrowser;

namespace ms::gui {

class AnnotationSelection;
class ProjectDocument;
class SceneWidget;
struct PreparedForView;
struct Specimen;

class SpecimenView : public QObject {
  Q_OBJECT
public:
  SpecimenView(ProjectDocument& document, AnnotationSelection& selection, SceneWidget& scene, QTextBrowser& report,
               QLabel& meshInfo, QObject* parent = nullptr);

  // Rebuilds the scene for the current specimen; fitCamera: the canonical lateral view. A surface
  // of preparationAheadMinimum() triangles or more that its read job did not prepare is prepared
  // on a worker thread (normals, VTK arrays, pick tree, stand-in): the view stays empty, the status
  // line says so, and the surface comes when ready, if its specimen is still the current one.
  void show(bool fitCamera = true);
  // True while the current specimen's surface is being prepared on a worker thread.
  bool preparing() const { return preparing_.mesh != nullptr; }
  int preparationAheadMinimum() const { return preparationAheadMinimum_; }
  void setPreparationAheadMinimum(int triangles) { preparationAheadMinimum_ = triangles; }
  // Only the check report (landmark, id and group edits, a finished topology check).
  void showReport();
  // A surface that is not (yet) in the list, e.g. a prepared one, with its report.
  void showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring);
  // The current specimen's canonical lateral view (View > Reset Camera). It stays framed as the
  // view changes size (docks opening, the window resized) until the user turns or zooms.
  void fitCamera();
  // A standard view (View menu): fitted again, like the canonical view, as the view changes size or
  // colour until the user turns or zooms.
  void setStandardView(viz::StandardView view);

  // Edges and colour change the shown surface in place (no new upload of a large mesh), or come
  // with the next show().
  bool showEdges() const { return showEdges_; }
  void setShowEdges(bool show);
  // Colours the surface by the named vertex field where the specimen has it ("" = solid).
  const std::string& colorBy() const { return colorBy_; }
  void setColorBy(const std::string& field);

signals:
  void sceneRebuilt();     // the scene was cleared and the surface added: overlays go on top now
  void shown(int row);     // the current specimen (-1: none) was shown anew
  void reportShown(int row);  // its check report was shown anew (e.g. the topology check ended)
  void colorByChanged();      // colorBy() changed (the Colour By menu's check follows)

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  // The current specimen's surface as show() added it; null mesh: none (nothing, or a preview).
  struct ShownSurface {
    std::shared_ptr<const TriangleMesh> mesh;  // held, so that a new mesh never takes its address
    viz::SceneView::SurfaceId id = 0;
  };
  // The shown surface when it is still the current specimen's, else null.
  const ShownSurface* currentShownSurface() const;
  viz::SurfaceStyle surfaceStyle() const;
  void applyColorBy(viz::SceneView::SurfaceId surface, const std::vector<ScalarField>& fields);
  // The last fit again (canonical or standard view) unless the user has turned or zoomed since.
  void refitUntouched();
  // The specimen's surface into the view from what was prepared for it (by its read job, by
  // preparesAhead, or kept when it was last shown), else prepared here.
  viz::SceneView::SurfaceId addSurface(const Specimen& specimen);
  // True when the surface waits for (or now starts) its preparation on a worker thread.
  bool preparesAhead(const Specimen& specimen);
  // The shown surface into kept_ (before the view is cleared), and kept_ back to at most the last.
  void keepShownSurface();
  void trimKeptSurfaces();
  void preparationDone(const std::shared_ptr<const TriangleMesh>& mesh, const std::shared_ptr<PreparedForView>& prepared,
                       const QString& error);

  ProjectDocument& document_;
  AnnotationSelection& selection_;
  SceneWidget& scene_;
  QTextBrowser& report_;
  QLabel& meshInfo_;
  bool showEdges_ = false;
  bool cameraTouched_ = false;
  std::optional<viz::StandardView> standardView_;  // the last fit was this standard view
  std::string colorBy_;
  ShownSurface shown_;
  // A preparation under way for the current specimen's mesh (null: none), and what it made.
  struct Preparing {
    std::shared_ptr<const TriangleMesh> mesh;
    bool fitCamera = false;
  };
  Preparing preparing_;
  std::shared_ptr<PreparedForView> preparedAhead_;
  // The large surface shown last, taken out of the view with its pick tree and stand-in, so that
  // coming back to its specimen costs only the upload and the frame (at most one is kept).
  std::vector<std::shared_ptr<PreparedForView>> kept_;
  int preparationAheadMinimum_ = 200000;  // below: about 90 ms with the pick tree, on the window's thread
};

}  // namespace ms::gui
