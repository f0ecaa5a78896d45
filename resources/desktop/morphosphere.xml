<?xml version="1.0" encoding="UTF-8"?>
<!-- MorphoSphere project files (docs/project-format.md): JSON whose "format" key is
     "morphosphere-project". Named *.msph.json by convention, or recognized by that key. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-morphosphere-project">
    <comment>MorphoSphere project</comment>
    <sub-class-of type="application/json"/>
    <icon name="morphosphere"/>
    <glob pattern="*.msph.json" weight="60"/>
    <magic priority="60">
      <match type="string" value="&quot;format&quot;: &quot;morphosphere-project&quot;" offset="0:256"/>
      <match type="string" value="&quot;format&quot;:&quot;morphosphere-project&quot;" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
