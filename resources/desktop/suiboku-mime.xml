<?xml version="1.0" encoding="UTF-8"?>
<!-- Installed as share/mime/packages/suiboku.xml: a .suiboku file is a Suiboku project. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-suiboku-project">
    <comment>Suiboku ink painting project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="suiboku"/>
    <glob pattern="*.suiboku"/>
  </mime-type>
</mime-info>
