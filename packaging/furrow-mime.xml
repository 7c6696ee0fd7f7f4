<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-furrow-project">
    <comment>Furrow project</comment>
    <comment xml:lang="bg">Проект на Furrow</comment>
    <comment xml:lang="zh_TW">Furrow 專案</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="application-json"/>
    <glob pattern="*.furrow"/>
  </mime-type>
</mime-info>
