<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata for software centres; packaging/check-resources validates it. -->
<component type="desktop-application">
  <id>org.morphosphere.MorphoSphere</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>MorphoSphere</name>
  <summary>Geometric morphometrics of closed surfaces such as brain endocasts</summary>
  <description>
    <p>
      MorphoSphere compares the shapes of closed, genus-0 surfaces that carry only a few homologous
      landmarks, such as endocranial casts. It maps every surface conformally onto the sphere, calibrates
      the maps on the landmarks so that they correspond, and remeshes all specimens consistently.
      Shape differences then appear as principal components, morphs, deformation grids and
      displacement and growth maps, following Specht, Lebrun and Zollikofer (2007).
    </p>
    <p>Features:</p>
    <ul>
      <li>Topology checks, explicit repairs and surface preparation from meshes or CT/MRI volumes</li>
      <li>Landmark files in CSV, Slicer markups, FCSV, PTS, NTS and STV formats</li>
      <li>Spherical conformal maps with distortion reports</li>
      <li>Landmark-matching diffeomorphisms of the sphere and consistent remeshes</li>
      <li>Procrustes analysis, PCA, group means and displacement and growth fields</li>
      <li>A command-line tool, morphosphere-cli, for batch work</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.morphosphere.MorphoSphere.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Biology</category>
  </categories>
  <keywords>
    <keyword>morphometrics</keyword>
    <keyword>endocast</keyword>
    <keyword>landmarks</keyword>
    <keyword>conformal map</keyword>
  </keywords>
  <provides>
    <binary>morphosphere</binary>
    <binary>morphosphere-cli</binary>
    <mediatype>application/x-morphosphere-project</mediatype>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-16">
      <description>
        <p>First release: the analysis pipeline, the command-line tool and the desktop application.</p>
      </description>
    </release>
  </releases>
</component>
