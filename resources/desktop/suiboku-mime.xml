<?xml version="1.0" encoding="UTF-8"?>
<!-- Installed as share/mime/packages/suiboku.xml: a .suiboku file is a Suiboku project; PLY and
     OFF meshes, which Debian 12's shared-mime-info does not define, get the types the desktop
     file claims (OBJ, STL and glTF are defined there already). -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-suiboku-project">
    <comment>Suiboku ink painting project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="suiboku"/>
    <glob pattern="*.suiboku"/>
  </mime-type>
  <mime-type type="model/x-ply">
    <comment>PLY 3D model</comment>
    <acronym>PLY</acronym>
    <expanded-acronym>Polygon File Format</expanded-acronym>
    <generic-icon name="image-x-generic"/>
    <magic priority="50">
      <match type="string" offset="0" value="ply\n"/>
      <match type="string" offset="0" value="ply\r\n"/>
    </magic>
    <glob pattern="*.ply"/>
  </mime-type>
  <mime-type type="model/x-off">
    <comment>OFF 3D model</comment>
    <acronym>OFF</acronym>
    <expanded-acronym>Object File Format</expanded-acronym>
    <generic-icon name="image-x-generic"/>
    <glob pattern="*.off"/>
  </mime-type>
</mime-info>
