<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en">
<context>
    <name>imulab::store::RecordingRepository</name>
    <message numerus="yes">
        <source>recording %1 is an input of %n stored result(s) (%2); results and their inputs are kept</source>
        <translation>
            <numerusform>recording %1 is an input of %n stored result (%2); results and their inputs are kept</numerusform>
            <numerusform>recording %1 is an input of %n stored results (%2); results and their inputs are kept</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::store::SessionRepository</name>
    <message numerus="yes">
        <source>session %1 holds %n stored result(s) (%2); results are never deleted, so the session stays: mark it aborted instead</source>
        <translation>
            <numerusform>session %1 holds %n stored result (%2); results are never deleted, so the session stays: mark it aborted instead</numerusform>
            <numerusform>session %1 holds %n stored results (%2); results are never deleted, so the session stays: mark it aborted instead</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::store::UnitRepository</name>
    <message numerus="yes">
        <source>unit %1 has %n stored result(s) (%2); results are never deleted, so the unit and its sessions stay</source>
        <translation>
            <numerusform>unit %1 has %n stored result (%2); results are never deleted, so the unit and its sessions stay</numerusform>
            <numerusform>unit %1 has %n stored results (%2); results are never deleted, so the unit and its sessions stay</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::AcquisitionStatus</name>
    <message numerus="yes">
        <source>%Ln frame(s)</source>
        <translation>
            <numerusform>%Ln frame</numerusform>
            <numerusform>%Ln frames</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln checksum error(s)</source>
        <translation>
            <numerusform>%Ln checksum error</numerusform>
            <numerusform>%Ln checksum errors</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln missing</source>
        <translation>
            <numerusform>%Ln missing</numerusform>
            <numerusform>%Ln missing</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%Ln reconnect(s)</source>
        <translation>
            <numerusform>%Ln reconnect</numerusform>
            <numerusform>%Ln reconnects</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::AllanView</name>
    <message numerus="yes">
        <source>%n curve(s) computed</source>
        <translation>
            <numerusform>%n curve computed</numerusform>
            <numerusform>%n curves computed</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n channel(s)</source>
        <translation>
            <numerusform>%n channel</numerusform>
            <numerusform>%n channels</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Result %1 reopened as it was computed (%n curve(s))</source>
        <translation>
            <numerusform>Result %1 reopened as it was computed (%n curve)</numerusform>
            <numerusform>Result %1 reopened as it was computed (%n curves)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::AsdPlot</name>
    <message numerus="yes">
        <source>beyond abort: %n line(s)</source>
        <translation>
            <numerusform>beyond abort: %n line</numerusform>
            <numerusform>beyond abort: %n lines</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>beyond alarm: %n line(s)</source>
        <translation>
            <numerusform>beyond alarm: %n line</numerusform>
            <numerusform>beyond alarm: %n lines</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::SerialPortsDialog</name>
    <message numerus="yes">
        <source>%n serial port(s) found.</source>
        <translation>
            <numerusform>%n serial port found.</numerusform>
            <numerusform>%n serial ports found.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::SixPositionPositionsPage</name>
    <message numerus="yes">
        <source>Resumed: %n position(s) acquired earlier are in the store.</source>
        <translation>
            <numerusform>Resumed: %n position acquired earlier is in the store.</numerusform>
            <numerusform>Resumed: %n positions acquired earlier are in the store.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>imulab::ui::UnitsBrowser</name>
    <message numerus="yes">
        <source>%n step(s)</source>
        <translation>
            <numerusform>%n step</numerusform>
            <numerusform>%n steps</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n recording(s)</source>
        <translation>
            <numerusform>%n recording</numerusform>
            <numerusform>%n recordings</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n session(s)</source>
        <translation>
            <numerusform>%n session</numerusform>
            <numerusform>%n sessions</numerusform>
        </translation>
    </message>
</context>
</TS>
