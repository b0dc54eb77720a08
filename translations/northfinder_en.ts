<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>nf::ui::ArchiveBrowser</name>
    <message numerus="yes">
        <source>&lt;p&gt;%n sessions selected.&lt;/p&gt;</source>
        <translation>
            <numerusform>&lt;p&gt;%n session selected.&lt;/p&gt;</numerusform>
            <numerusform>&lt;p&gt;%n sessions selected.&lt;/p&gt;</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>&lt;b&gt;Repeatability&lt;/b&gt; of %n sessions: mean %1, standard deviation %2, spread %3</source>
        <translation>
            <numerusform>&lt;b&gt;Repeatability&lt;/b&gt; of %n session: mean %1, standard deviation %2, spread %3</numerusform>
            <numerusform>&lt;b&gt;Repeatability&lt;/b&gt; of %n sessions: mean %1, standard deviation %2, spread %3</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>Delete %n sessions with their results and raw samples? This cannot be undone.</source>
        <translation>
            <numerusform>Delete %n session with its results and raw samples? This cannot be undone.</numerusform>
            <numerusform>Delete %n sessions with their results and raw samples? This cannot be undone.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nf::ui::CharacteriseDialog</name>
    <message numerus="yes">
        <source>%n recording(s)</source>
        <translation>
            <numerusform>%n recording</numerusform>
            <numerusform>%n recordings</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>nf::ui::ExportDialogs</name>
    <message numerus="yes">
        <source>This export takes one session, but %n are selected.</source>
        <translation>
            <numerusform>This export takes one session, but %n is selected.</numerusform>
            <numerusform>This export takes one session, but %n are selected.</numerusform>
        </translation>
    </message>
</context>
</TS>
