<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>ExtractCommand</name>
    <message>
        <source>Extract</source>
        <translation>Extrahieren</translation>
    </message>
</context>
<context>
    <name>SplitCommand</name>
    <message>
        <source>Split (μ %1)</source>
        <translation>Teilen (μ %1)</translation>
    </message>
</context>
<context>
    <name>StrokeEditCommand</name>
    <message>
        <source>Split</source>
        <translation>Teilen</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Wählen</translation>
    </message>
    <message>
        <source>Unpick</source>
        <translation>Abwählen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Insert</source>
        <translation>Einfügen</translation>
    </message>
    <message>
        <source>Extend</source>
        <translation>Verlängern</translation>
    </message>
    <message>
        <source>Thickness</source>
        <translation>Stärke</translation>
    </message>
    <message>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
</context>
<context>
    <name>main</name>
    <message>
        <source>Recover</source>
        <translation>Wiederherstellen</translation>
    </message>
    <message>
        <source>Suiboku did not close cleanly. Recover the autosaved painting %1?</source>
        <translation>Suiboku wurde nicht sauber beendet. Das automatisch gesicherte Bild %1 wiederherstellen?</translation>
    </message>
</context>
<context>
    <name>suiboku::OptionSpec</name>
    <message>
        <source>Splitting ratio μ</source>
        <translation>Teilungsverhältnis μ</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Detail</translation>
    </message>
    <message>
        <source>Min width t_min</source>
        <translation>Kleinste Breite t_min</translation>
    </message>
    <message>
        <source>Max width t_max</source>
        <translation>Größte Breite t_max</translation>
    </message>
    <message>
        <source>Dipped ratio λ</source>
        <translation>Tauchverhältnis λ</translation>
    </message>
    <message>
        <source>Dip time T_dip</source>
        <translation>Tauchzeit T_dip</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::Autosave</name>
    <message>
        <source>Autosave</source>
        <translation>Automatisch sichern</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::CalibrationWizard</name>
    <message>
        <source>Calibrate the arm</source>
        <translation>Den Arm kalibrieren</translation>
    </message>
    <message>
        <source>The test sheet is being painted: wait until it is done.</source>
        <translation>Das Testblatt wird gemalt: warten Sie, bis es fertig ist.</translation>
    </message>
    <message>
        <source>Not connected: go back and connect the arm.</source>
        <translation>Nicht verbunden: gehen Sie zurück und verbinden Sie den Arm.</translation>
    </message>
    <message>
        <source>Nothing measured yet: nothing written.</source>
        <translation>Noch nichts gemessen: nichts geschrieben.</translation>
    </message>
    <message>
        <source>Cancel the calibration</source>
        <translation>Kalibrierung abbrechen</translation>
    </message>
    <message>
        <source>The probes made so far are lost. Cancel the calibration?</source>
        <translation>Die bisherigen Messpunkte gehen verloren. Kalibrierung abbrechen?</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::ConnectPage</name>
    <message>
        <source>Connect the arm</source>
        <translation>Den Arm verbinden</translation>
    </message>
    <message>
        <source>Mount the brush, lay the sheet and the two ink stones where they will stay, connect the Magician and home it.</source>
        <translation>Setzen Sie den Pinsel ein, legen Sie das Blatt und die beiden Tuschsteine an ihren festen Platz, verbinden Sie den Magician und fahren Sie ihn in die Grundstellung.</translation>
    </message>
    <message>
        <source>&amp;Connect</source>
        <translation>&amp;Verbinden</translation>
    </message>
    <message>
        <source>&amp;Home</source>
        <translation>&amp;Grundstellung</translation>
    </message>
    <message>
        <source>Port:</source>
        <translation>Anschluss:</translation>
    </message>
    <message>
        <source>Connected to %1. Home the arm.</source>
        <translation>Verbunden mit %1. Fahren Sie den Arm in die Grundstellung.</translation>
    </message>
    <message>
        <source>Homed; the tip is at %1.</source>
        <translation>In Grundstellung; die Spitze ist bei %1.</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::CornersPage</name>
    <message>
        <source>The paper&apos;s corners</source>
        <translation>Die Ecken des Papiers</translation>
    </message>
    <message>
        <source>Jog the tip over each corner of the sheet (at least 3; all 4 is better), lower it until the bristles just touch, say so, lift it.</source>
        <translation>Fahren Sie die Spitze über jede Ecke des Blatts (mindestens 3, besser alle 4), senken Sie sie, bis die Borsten gerade berühren, bestätigen Sie und heben Sie sie an.</translation>
    </message>
    <message>
        <source>The tip touches a &amp;corner</source>
        <translation>Die Spitze berührt eine &amp;Ecke</translation>
    </message>
    <message>
        <source>&amp;Forget the last corner</source>
        <translation>Letzte Ecke &amp;verwerfen</translation>
    </message>
    <message>
        <source>corner %1 at %2
</source>
        <translation>Ecke %1 bei %2
</translation>
    </message>
    <message numerus="yes">
        <source>%n more corner(s) needed</source>
        <translation>
            <numerusform>noch %n Ecke nötig</numerusform>
            <numerusform>noch %n Ecken nötig</numerusform>
        </translation>
    </message>
    <message>
        <source>paper plane from %1 corners: largest residual %2 mm, tilt %3 deg</source>
        <translation>Papierebene aus %1 Ecken: größtes Residuum %2 mm, Neigung %3 Grad</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::FitPage</name>
    <message>
        <source>The fit</source>
        <translation>Die Anpassung</translation>
    </message>
    <message>
        <source>The measured widths, the line h − h_tip = w·t + b and the monotone table the planner paints by.</source>
        <translation>Die gemessenen Breiten, die Gerade h − h_tip = w·t + b und die monotone Tabelle, nach der der Planer malt.</translation>
    </message>
    <message>
        <source>descent  width  residual  monotone
</source>
        <translation>Absenkung  Breite  Residuum  monoton
</translation>
    </message>
    <message>
        <source>
w = %1 mm per mm of width
b = %2 mm
R² = %3
</source>
        <translation>
w = %1 mm je mm Breite
b = %2 mm
R² = %3
</translation>
    </message>
    <message>
        <source>tip touches the paper at z = %1 mm at its centre</source>
        <translation>die Spitze berührt das Papier in seiner Mitte bei z = %1 mm</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::InkPreview</name>
    <message>
        <source>Not plannable on this calibration: %1</source>
        <translation>Mit dieser Kalibrierung nicht planbar: %1</translation>
    </message>
    <message>
        <source>Preview of this view — Extract (Ctrl+E) keeps it</source>
        <translation>Vorschau dieses Blickwinkels — Extrahieren (Strg+E) übernimmt ihn</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::JogPad</name>
    <message>
        <source>x+ (↑)</source>
        <translation>x+ (↑)</translation>
    </message>
    <message>
        <source>y+ (←)</source>
        <translation>y+ (←)</translation>
    </message>
    <message>
        <source>y− (→)</source>
        <translation>y− (→)</translation>
    </message>
    <message>
        <source>x− (↓)</source>
        <translation>x− (↓)</translation>
    </message>
    <message>
        <source>z+ (Page Up)</source>
        <translation>z+ (Bild auf)</translation>
    </message>
    <message>
        <source>z− (Page Down)</source>
        <translation>z− (Bild ab)</translation>
    </message>
    <message>
        <source>r+</source>
        <translation>r+</translation>
    </message>
    <message>
        <source>r−</source>
        <translation>r−</translation>
    </message>
    <message>
        <source>%1 mm</source>
        <translation>%1 mm</translation>
    </message>
    <message>
        <source>tip at x %1, y %2, z %3 mm</source>
        <translation>Spitze bei x %1, y %2, z %3 mm</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::MainWindow</name>
    <message>
        <source>Strokes</source>
        <translation>Striche</translation>
    </message>
    <message>
        <source>Model</source>
        <translation>Modell</translation>
    </message>
    <message>
        <source>New viewpoint: Extract (Ctrl+E) draws it</source>
        <translation>Neuer Blickwinkel: Extrahieren (Strg+E) zeichnet ihn</translation>
    </message>
    <message>
        <source>Robot</source>
        <translation>Roboter</translation>
    </message>
    <message>
        <source>History</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>Locate the mesh %1</source>
        <translation>Das Netz %1 suchen</translation>
    </message>
    <message>
        <source>Meshes (*.ply *.obj *.off *.stl *.gltf *.glb)</source>
        <translation>Netze (*.ply *.obj *.off *.stl *.gltf *.glb)</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>Extracting: %1</source>
        <translation>Extrahiere: %1</translation>
    </message>
    <message>
        <source>Extracted %1 polylines, %2 strokes picked</source>
        <translation>%1 Linienzüge extrahiert, %2 Striche gewählt</translation>
    </message>
    <message>
        <source>Extract</source>
        <translation>Extrahieren</translation>
    </message>
    <message>
        <source>Extract cancelled</source>
        <translation>Extrahieren abgebrochen</translation>
    </message>
    <message>
        <source>Loaded the mesh %1</source>
        <translation>Netz %1 geladen</translation>
    </message>
    <message>
        <source>Loading the mesh</source>
        <translation>Lade das Netz</translation>
    </message>
    <message>
        <source>Loading the mesh cancelled</source>
        <translation>Laden des Netzes abgebrochen</translation>
    </message>
    <message>
        <source>Open</source>
        <translation>Öffnen</translation>
    </message>
    <message>
        <source>Locating the mesh</source>
        <translation>Suche das Netz</translation>
    </message>
    <message>
        <source>The mesh has changed</source>
        <translation>Das Netz hat sich geändert</translation>
    </message>
    <message>
        <source>Nothing to extract: open a mesh first (File → Open mesh, Ctrl+Shift+O)</source>
        <translation>Nichts zu extrahieren: zuerst ein Netz öffnen (Datei → Netz öffnen, Strg+Umschalt+O)</translation>
    </message>
    <message>
        <source>Extract is already running</source>
        <translation>Extrahieren läuft bereits</translation>
    </message>
    <message>
        <source>Save</source>
        <translation>Speichern</translation>
    </message>
    <message>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <source>Export PNG</source>
        <translation>PNG exportieren</translation>
    </message>
    <message>
        <source>Export SVG</source>
        <translation>SVG exportieren</translation>
    </message>
    <message>
        <source>Recovered %1; save it under a name to keep it</source>
        <translation>%1 wiederhergestellt; unter einem Namen speichern, um es zu behalten</translation>
    </message>
    <message>
        <source>untitled</source>
        <translation>unbenannt</translation>
    </message>
    <message>
        <source>Save project as</source>
        <translation>Projekt speichern unter</translation>
    </message>
    <message>
        <source>Suiboku (*.suiboku)</source>
        <translation>Suiboku (*.suiboku)</translation>
    </message>
    <message>
        <source>Nothing to export: open a mesh or a project first</source>
        <translation>Nichts zu exportieren: zuerst ein Netz oder ein Projekt öffnen</translation>
    </message>
    <message>
        <source>Export %1</source>
        <translation>%1 exportieren</translation>
    </message>
    <message>
        <source>%1 (*.%2)</source>
        <translation>%1 (*.%2)</translation>
    </message>
    <message>
        <source>Exported %1</source>
        <translation>%1 exportiert</translation>
    </message>
    <message>
        <source>Nothing selected: select strokes with the Select tool (S) first</source>
        <translation>Nichts ausgewählt: zuerst Striche mit dem Werkzeug Auswählen (S) auswählen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <source>Unsaved changes</source>
        <translation>Ungespeicherte Änderungen</translation>
    </message>
    <message>
        <source>The painting has unsaved changes. Save them first?</source>
        <translation>Das Bild hat ungespeicherte Änderungen. Zuerst speichern?</translation>
    </message>
    <message>
        <source>Save project</source>
        <translation>Projekt speichern</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <source>%1 %2</source>
        <translation>%1: %2</translation>
    </message>
    <message>
        <source>&amp;Delete selected strokes</source>
        <translation>Ausgewählte Striche &amp;löschen</translation>
    </message>
    <message>
        <source>E&amp;xtract</source>
        <translation>E&amp;xtrahieren</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>&amp;New</source>
        <translation>&amp;Neu</translation>
    </message>
    <message>
        <source>Open &amp;mesh…</source>
        <translation>&amp;Netz öffnen…</translation>
    </message>
    <message>
        <source>Open mesh</source>
        <translation>Netz öffnen</translation>
    </message>
    <message>
        <source>&amp;Open project…</source>
        <translation>Projekt &amp;öffnen…</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Speichern</translation>
    </message>
    <message>
        <source>Save &amp;as…</source>
        <translation>Speichern &amp;unter…</translation>
    </message>
    <message>
        <source>Export &amp;PNG…</source>
        <translation>&amp;PNG exportieren…</translation>
    </message>
    <message>
        <source>Export &amp;SVG…</source>
        <translation>S&amp;VG exportieren…</translation>
    </message>
    <message>
        <source>&amp;Close</source>
        <translation>Schl&amp;ießen</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Auswählen</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Wählen</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>Insert</source>
        <translation>Einfügen</translation>
    </message>
    <message>
        <source>Extend</source>
        <translation>Verlängern</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>No layer</source>
        <translation>Keine Ebene</translation>
    </message>
    <message>
        <source>Shaded model</source>
        <translation>Schattiertes Modell</translation>
    </message>
    <message>
        <source>Rough contours</source>
        <translation>Rohe Konturen</translation>
    </message>
    <message>
        <source>Simplified contours</source>
        <translation>Vereinfachte Konturen</translation>
    </message>
    <message>
        <source>The layer under the strokes</source>
        <translation>Die Ebene unter den Strichen</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>Ver&amp;größern</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>Ver&amp;kleinern</translation>
    </message>
    <message>
        <source>&amp;Fit</source>
        <translation>&amp;Einpassen</translation>
    </message>
    <message>
        <source>&amp;Reset layout</source>
        <translation>Anordnung &amp;zurücksetzen</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>&amp;User guide</source>
        <translation>&amp;Benutzerhandbuch</translation>
    </message>
    <message>
        <source>Could not open the user guide %1</source>
        <translation>Das Benutzerhandbuch %1 ließ sich nicht öffnen</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About Suiboku</source>
        <translation>&amp;Über Suiboku</translation>
    </message>
    <message>
        <source>About Suiboku</source>
        <translation>Über Suiboku</translation>
    </message>
    <message>
        <source>&lt;b&gt;Suiboku %1&lt;/b&gt;&lt;p&gt;Turns a 3D model into an oriental ink painting drawn by a Dobot Magician.&lt;/p&gt;</source>
        <translation>&lt;b&gt;Suiboku %1&lt;/b&gt;&lt;p&gt;Macht aus einem 3D-Modell eine ostasiatische Tuschmalerei, gemalt von einem Dobot Magician.&lt;/p&gt;</translation>
    </message>
    <message>
        <source>About &amp;Qt</source>
        <translation>Über &amp;Qt</translation>
    </message>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Keys</source>
        <translation>Tasten</translation>
    </message>
    <message>
        <source>New up axis: Extract (Ctrl+E) draws it</source>
        <translation>Neue Hochachse: Extrahieren (Strg+E) zeichnet sie</translation>
    </message>
    <message>
        <source>Up</source>
        <translation>Oben</translation>
    </message>
    <message>
        <source>&amp;Robot</source>
        <translation>&amp;Roboter</translation>
    </message>
    <message>
        <source>&amp;Calibrate…</source>
        <translation>&amp;Kalibrieren…</translation>
    </message>
    <message>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <source>Preview of this view: Extract (Ctrl+E) keeps it</source>
        <translation>Vorschau dieses Blickwinkels: Extrahieren (Strg+E) übernimmt ihn</translation>
    </message>
    <message>
        <source>No preview: %1</source>
        <translation>Keine Vorschau: %1</translation>
    </message>
    <message>
        <source>Use the new calibration</source>
        <translation>Neue Kalibrierung verwenden</translation>
    </message>
    <message>
        <source>Use %1 in the robot panel for plans and the preview?</source>
        <translation>%1 im Roboterbereich für Pläne und die Vorschau verwenden?</translation>
    </message>
    <message>
        <source>The robot panel uses %1</source>
        <translation>Der Roboterbereich verwendet %1</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::ModelView</name>
    <message>
        <source>Open a mesh</source>
        <translation>Ein Netz öffnen</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::PaintingSummary</name>
    <message>
        <source>The painting&apos;s picked strokes on the paper, as suiboku-cli info prints them</source>
        <translation>Die gewählten Striche des Bildes auf dem Papier, wie suiboku-cli info sie ausgibt</translation>
    </message>
    <message>
        <source>No strokes yet</source>
        <translation>Noch keine Striche</translation>
    </message>
    <message>
        <source>%1 strokes (%2 outside, %3 inside) · median %4 mm, total %5 mm · %6 % under %7 mm · %8 side by side</source>
        <translation>%1 Striche (%2 außen, %3 innen) · Median %4 mm, gesamt %5 mm · %6 % unter %7 mm · %8 nebeneinander</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::PhotoPage</name>
    <message>
        <source>The sheet&apos;s photo</source>
        <translation>Das Foto des Blatts</translation>
    </message>
    <message>
        <source>Open the phone&apos;s photo of the sheet: its registration marks are found and each stroke&apos;s width measured.</source>
        <translation>Öffnen Sie das Handyfoto des Blatts: seine Passmarken werden gefunden und die Breite jedes Strichs gemessen.</translation>
    </message>
    <message>
        <source>&amp;Open…</source>
        <translation>Ö&amp;ffnen…</translation>
    </message>
    <message>
        <source>&amp;Measure</source>
        <translation>&amp;Messen</translation>
    </message>
    <message>
        <source>Images (*.jpg *.jpeg *.png)</source>
        <translation>Bilder (*.jpg *.jpeg *.png)</translation>
    </message>
    <message>
        <source>Marks found (red), the sheet&apos;s outline (green), each stroke&apos;s widest place (blue); perspective %1 deg.</source>
        <translation>Gefundene Marken (rot), der Umriss des Blatts (grün), die breiteste Stelle jedes Strichs (blau); Perspektive %1 Grad.</translation>
    </message>
    <message>
        <source>paint the test sheet first</source>
        <translation>erst das Testblatt malen</translation>
    </message>
    <message>
        <source>Measuring %1…</source>
        <translation>%1 wird vermessen…</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::RobotPanel</name>
    <message>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <source>Port</source>
        <translation>Anschluss</translation>
    </message>
    <message>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <source>Travel order</source>
        <translation>Reihenfolge nach Weg</translation>
    </message>
    <message>
        <source>Artist order</source>
        <translation>Reihenfolge des Künstlers</translation>
    </message>
    <message>
        <source>Order</source>
        <translation>Reihenfolge</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Planen</translation>
    </message>
    <message>
        <source>Not planned</source>
        <translation>Nicht geplant</translation>
    </message>
    <message>
        <source>Draw</source>
        <translation>Malen</translation>
    </message>
    <message>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <source>Resume</source>
        <translation>Fortsetzen</translation>
    </message>
    <message>
        <source>Stop</source>
        <translation>Stopp</translation>
    </message>
    <message>
        <source>JSON (*.json)</source>
        <translation>JSON (*.json)</translation>
    </message>
    <message>
        <source>Simulated Dobot</source>
        <translation>Simulierter Dobot</translation>
    </message>
    <message>
        <source>Listing the serial ports</source>
        <translation>Serielle Anschlüsse auflisten</translation>
    </message>
    <message>
        <source>%1 strokes, %2 dips, drawn %3 mm, travel %4 mm, about %5 s</source>
        <translation>%1 Striche, %2 Tauchgänge, gemalt %3 mm, Leerweg %4 mm, etwa %5 s</translation>
    </message>
    <message>
        <source>An unfinished drawing of this plan: %1 of %2 strokes done — Resume continues it</source>
        <translation>Eine unvollendete Malerei dieses Plans: %1 von %2 Strichen fertig — Fortsetzen macht weiter</translation>
    </message>
    <message>
        <source>Refused: see the message</source>
        <translation>Abgelehnt: siehe die Meldung</translation>
    </message>
    <message>
        <source>Resuming…</source>
        <translation>Setze fort…</translation>
    </message>
    <message>
        <source>Drawing…</source>
        <translation>Male…</translation>
    </message>
    <message>
        <source>already complete</source>
        <translation>bereits fertig</translation>
    </message>
    <message>
        <source>finished: %1 strokes drawn</source>
        <translation>fertig: %1 Striche gemalt</translation>
    </message>
    <message>
        <source>paused after %1 of %2 strokes</source>
        <translation>angehalten nach %1 von %2 Strichen</translation>
    </message>
    <message>
        <source>stopped after %1 of %2 strokes</source>
        <translation>gestoppt nach %1 von %2 Strichen</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
    <message>
        <source>%1 of %2 strokes, about %3 s left</source>
        <translation>%1 von %2 Strichen, noch etwa %3 s</translation>
    </message>
    <message>
        <source>Lead the brush for its lag</source>
        <translation>Pinsel für sein Nachschleppen vorausführen</translation>
    </message>
    <message>
        <source>Move the handle ahead of the stroke by the calibrated lag, so that the bent brush&apos;s contact follows the curve</source>
        <translation>Den Griff um den kalibrierten Nachlauf vor dem Strich führen, damit die Auflage des gebogenen Pinsels der Kurve folgt</translation>
    </message>
    <message>
        <source>Preview as the arm paints</source>
        <translation>Vorschau, wie der Arm malt</translation>
    </message>
    <message>
        <source>The ink preview through the calibrated brush: its lag, its widths, on the calibrated sheet</source>
        <translation>Die Tuschevorschau durch den kalibrierten Pinsel: sein Nachlauf, seine Breiten, auf dem kalibrierten Blatt</translation>
    </message>
    <message numerus="yes">
        <source>… and %n more stroke(s)</source>
        <translation>
            <numerusform>… und %n weiterer Strich</numerusform>
            <numerusform>… und %n weitere Striche</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n stroke(s) want widths the calibration did not measure</source>
        <translation>
            <numerusform>%n Strich verlangt Breiten, die die Kalibrierung nicht gemessen hat</numerusform>
            <numerusform>%n Striche verlangen Breiten, die die Kalibrierung nicht gemessen hat</numerusform>
        </translation>
    </message>
    <message>
        <source>name the arm&apos;s port</source>
        <translation>den Anschluss des Arms angeben</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::SavePage</name>
    <message>
        <source>Save the calibration</source>
        <translation>Die Kalibrierung speichern</translation>
    </message>
    <message>
        <source>Nothing has been written yet: Finish writes the calibration here. Pass it to the robot panel (or --calibration FILE).</source>
        <translation>Noch ist nichts geschrieben: Fertigstellen schreibt die Kalibrierung hierhin. Geben Sie sie dem Roboterfeld (oder --calibration DATEI).</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Durchsuchen…</translation>
    </message>
    <message>
        <source>Calibration (*.json)</source>
        <translation>Kalibrierung (*.json)</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::SheetPage</name>
    <message>
        <source>Paint the test sheet</source>
        <translation>Das Testblatt malen</translation>
    </message>
    <message>
        <source>One stroke per descent (paper Table I), four registration marks and the test curve, on the sheet just probed.</source>
        <translation>Ein Strich je Absenkung (Tabelle I des Artikels), vier Passmarken und die Testkurve, auf dem eben vermessenen Blatt.</translation>
    </message>
    <message>
        <source>&amp;Paint the test sheet</source>
        <translation>Testblatt &amp;malen</translation>
    </message>
    <message>
        <source>The probes changed since the sheet was painted: paint it again.</source>
        <translation>Die Messpunkte haben sich seit dem Malen des Blatts geändert: malen Sie es erneut.</translation>
    </message>
    <message>
        <source>Load the thick stone with ink, then paint.</source>
        <translation>Füllen Sie den Stein für dunkle Tusche, dann malen Sie.</translation>
    </message>
    <message>
        <source>Painting %1 strokes…</source>
        <translation>%1 Striche werden gemalt…</translation>
    </message>
    <message>
        <source>stopped before the sheet was done</source>
        <translation>angehalten, bevor das Blatt fertig war</translation>
    </message>
    <message>
        <source>The test sheet is painted. Let the ink dry, photograph the whole sheet from above, upright, all four marks in the frame.</source>
        <translation>Das Testblatt ist gemalt. Lassen Sie die Tusche trocknen und fotografieren Sie das ganze Blatt von oben, aufrecht, alle vier Marken im Bild.</translation>
    </message>
    <message>
        <source>The test sheet was not finished: %1</source>
        <translation>Das Testblatt wurde nicht fertig: %1</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::StonesPage</name>
    <message>
        <source>The ink stones</source>
        <translation>Die Tuschsteine</translation>
    </message>
    <message>
        <source>Lower the tip onto the ink&apos;s surface over each stone&apos;s centre and say which stone it is on. A stone not probed keeps the base calibration&apos;s place.</source>
        <translation>Senken Sie die Spitze über der Mitte jedes Steins auf die Tuscheoberfläche und sagen Sie, auf welchem Stein sie ist. Ein nicht vermessener Stein behält den Platz der Grundkalibrierung.</translation>
    </message>
    <message>
        <source>On the &amp;light stone</source>
        <translation>Auf dem &amp;hellen Stein</translation>
    </message>
    <message>
        <source>On the &amp;thick stone</source>
        <translation>Auf dem &amp;dunklen Stein</translation>
    </message>
    <message>
        <source>%1 ink at %2</source>
        <translation>%1e Tusche bei %2</translation>
    </message>
    <message>
        <source>%1 ink: not probed (the base calibration&apos;s, at %2)</source>
        <translation>%1e Tusche: nicht vermessen (die der Grundkalibrierung, bei %2)</translation>
    </message>
    <message>
        <source>light</source>
        <translation>hell</translation>
    </message>
    <message>
        <source>thick</source>
        <translation>dunkl</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::StrokeCanvas</name>
    <message>
        <source>Insert</source>
        <translation>Einfügen</translation>
    </message>
    <message>
        <source>Extend</source>
        <translation>Verlängern</translation>
    </message>
    <message>
        <source>Merge: now click the stroke to join to it</source>
        <translation>Verbinden: jetzt den anzuschließenden Strich anklicken</translation>
    </message>
    <message>
        <source>Extend: click the new points, Enter to finish</source>
        <translation>Verlängern: die neuen Punkte anklicken, Eingabe beendet</translation>
    </message>
    <message>
        <source>Merge cancelled: no ink joins the two strokes</source>
        <translation>Verbinden abgebrochen: keine Tusche verbindet die beiden Striche</translation>
    </message>
    <message>
        <source>Merge</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <source>No line of the drawing joins these two strokes: the bridge would cross blank paper.</source>
        <translation>Keine Linie der Zeichnung verbindet diese beiden Striche: die Brücke liefe über leeres Papier.</translation>
    </message>
    <message>
        <source>Join them with a straight bridge? (Shift+click merges straight without asking.)</source>
        <translation>Mit einer geraden Brücke verbinden? (Umschalt+Klick verbindet gerade, ohne zu fragen.)</translation>
    </message>
    <message>
        <source>Straight bridge</source>
        <translation>Gerade Brücke</translation>
    </message>
    <message>
        <source>Stroke %1: %2 px, %3, %4</source>
        <translation>Strich %1: %2 px, %3, %4</translation>
    </message>
    <message>
        <source>outside</source>
        <translation>außen</translation>
    </message>
    <message>
        <source>inside</source>
        <translation>innen</translation>
    </message>
    <message>
        <source>picked</source>
        <translation>gewählt</translation>
    </message>
    <message>
        <source>not picked</source>
        <translation>nicht gewählt</translation>
    </message>
    <message>
        <source>Select</source>
        <translation>Auswählen</translation>
    </message>
    <message>
        <source>Pick</source>
        <translation>Wählen</translation>
    </message>
    <message>
        <source>Delete</source>
        <translation>Löschen</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::StylePanel</name>
    <message>
        <source>Noutan, light to dark</source>
        <translation>Noutan, hell nach dunkel</translation>
    </message>
    <message>
        <source>Noutan, dark ink</source>
        <translation>Noutan, dunkle Tusche</translation>
    </message>
    <message>
        <source>Noutan, light ink</source>
        <translation>Noutan, helle Tusche</translation>
    </message>
    <message>
        <source>Kasure (dry brush)</source>
        <translation>Kasure (trockener Pinsel)</translation>
    </message>
    <message>
        <source>Ink</source>
        <translation>Tusche</translation>
    </message>
    <message>
        <source>Width</source>
        <translation>Breite</translation>
    </message>
    <message>
        <source>Style</source>
        <translation>Stil</translation>
    </message>
    <message>
        <source>%1 polylines</source>
        <translation>%1 Linienzüge</translation>
    </message>
    <message>
        <source>extract to split again</source>
        <translation>extrahieren, um neu zu teilen</translation>
    </message>
    <message>
        <source>t_max %1 px, t_min %2 px on %3 strokes</source>
        <translation>t_max %1 px, t_min %2 px auf %3 Strichen</translation>
    </message>
    <message>
        <source>λ %1/%2, T_dip %3 s</source>
        <translation>λ %1/%2, T_dip %3 s</translation>
    </message>
    <message>
        <source>Which inner lines the painting draws: 0 the outline only, 1 rich</source>
        <translation>Welche inneren Linien das Bild zeichnet: 0 nur der Umriss, 1 reich</translation>
    </message>
    <message>
        <source>Detail</source>
        <translation>Detail</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::TipPage</name>
    <message>
        <source>The tip&apos;s height</source>
        <translation>Die Höhe der Spitze</translation>
    </message>
    <message>
        <source>Over the middle of the sheet, step the tip down 0.5 mm at a time until it touches the paper, and say so.</source>
        <translation>Senken Sie die Spitze über der Blattmitte in Schritten von 0,5 mm, bis sie das Papier berührt, und bestätigen Sie.</translation>
    </message>
    <message>
        <source>Over the &amp;centre</source>
        <translation>Über die &amp;Mitte</translation>
    </message>
    <message>
        <source>&amp;Down 0.5 mm</source>
        <translation>&amp;Ab 0,5 mm</translation>
    </message>
    <message>
        <source>&amp;Up 0.5 mm</source>
        <translation>A&amp;uf 0,5 mm</translation>
    </message>
    <message>
        <source>Down 0.&amp;1 mm</source>
        <translation>Ab 0,&amp;1 mm</translation>
    </message>
    <message>
        <source>It &amp;touches</source>
        <translation>Sie &amp;berührt</translation>
    </message>
    <message>
        <source>tip at %1</source>
        <translation>Spitze bei %1</translation>
    </message>
    <message>
        <source>The tip&apos;s touch is not probed yet.</source>
        <translation>Die Berührung der Spitze ist noch nicht vermessen.</translation>
    </message>
    <message>
        <source>tip touched at %1: it touches the paper at z = %2 mm at its centre</source>
        <translation>Spitze berührte bei %1: sie berührt das Papier in seiner Mitte bei z = %2 mm</translation>
    </message>
</context>
<context>
    <name>suiboku::ui::UpAxisBox</name>
    <message>
        <source>Which axis of the model points up in the painting; Auto guesses from how the model would stand</source>
        <translation>Welche Achse des Modells im Bild nach oben zeigt; Automatisch rät, wie das Modell stehen würde</translation>
    </message>
    <message>
        <source>Auto</source>
        <translation>Automatisch</translation>
    </message>
    <message>
        <source>Auto (%1)</source>
        <translation>Automatisch (%1)</translation>
    </message>
</context>
</TS>
