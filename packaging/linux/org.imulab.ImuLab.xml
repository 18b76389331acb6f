<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-imulab-session">
    <comment>IMU Reliability Lab session transfer</comment>
    <sub-class-of type="application/vnd.sqlite3"/>
    <glob pattern="*.imulab"/>
  </mime-type>
</mime-info>
