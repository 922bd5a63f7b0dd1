<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>Jobs</name>
    <message>
        <source>label set %1: %2 moving objects, %3 s per scan</source>
        <translation>Markierungssatz %1: %2 bewegte Objekte, %3 s pro Scan</translation>
    </message>
    <message>
        <source>exported %1 scans of %2 sequences</source>
        <translation>%1 Scans aus %2 Sequenzen exportiert</translation>
    </message>
    <message>
        <source>label set %1: 3D-MiniNet, %2 s per scan</source>
        <translation>Markierungssatz %1: 3D-MiniNet, %2 s pro Scan</translation>
    </message>
    <message>
        <source>LOAM: %1 ms per scan, %2 of the features dynamic</source>
        <translation>LOAM: %1 ms pro Scan, %2 der Merkmale dynamisch</translation>
    </message>
    <message>
        <source>model %1: %2 epochs, no validation set</source>
        <translation>Modell %1: %2 Epochen, keine Validierungsmenge</translation>
    </message>
    <message>
        <source>label set %1: 3D-MiniNet, %2 s per scan, scans compared along their poses refined by ICP</source>
        <translation>Markierungssatz %1: 3D-MiniNet, %2 s pro Scan, Scans entlang ihrer per ICP verfeinerten Posen verglichen</translation>
    </message>
    <message>
        <source>mean IoU %1, pooled IoU %2; recall by distance: %3</source>
        <translation>mittlerer IoU %1, gesamter IoU %2; Trefferquote nach Entfernung: %3</translation>
    </message>
    <message>
        <source>model %1: validation IoU %2 at its threshold %3 (eval&apos;s protocol, %4-%5 m) after %6 epochs</source>
        <translation>Modell %1: Validierungs-IoU %2 bei seiner Schwelle %3 (Protokoll von eval, %4–%5 m) nach %6 Epochen</translation>
    </message>
    <message>
        <source>; by validation set: %1</source>
        <translation>; je Validierungsmenge: %1</translation>
    </message>
</context>
<context>
    <name>LabelClass</name>
    <message>
        <source>unlabeled</source>
        <translation>unmarkiert</translation>
    </message>
    <message>
        <source>outlier</source>
        <translation>Ausreißer</translation>
    </message>
    <message>
        <source>static</source>
        <translation>statisch</translation>
    </message>
    <message>
        <source>car</source>
        <translation>Auto</translation>
    </message>
    <message>
        <source>bicycle</source>
        <translation>Fahrrad</translation>
    </message>
    <message>
        <source>bus</source>
        <translation>Bus</translation>
    </message>
    <message>
        <source>motorcycle</source>
        <translation>Motorrad</translation>
    </message>
    <message>
        <source>on-rails</source>
        <translation>Schienenfahrzeug</translation>
    </message>
    <message>
        <source>truck</source>
        <translation>Lastwagen</translation>
    </message>
    <message>
        <source>other-vehicle</source>
        <translation>anderes Fahrzeug</translation>
    </message>
    <message>
        <source>person</source>
        <translation>Person</translation>
    </message>
    <message>
        <source>bicyclist</source>
        <translation>Radfahrer</translation>
    </message>
    <message>
        <source>motorcyclist</source>
        <translation>Motorradfahrer</translation>
    </message>
    <message>
        <source>road</source>
        <translation>Straße</translation>
    </message>
    <message>
        <source>parking</source>
        <translation>Parkfläche</translation>
    </message>
    <message>
        <source>sidewalk</source>
        <translation>Gehweg</translation>
    </message>
    <message>
        <source>other-ground</source>
        <translation>anderer Boden</translation>
    </message>
    <message>
        <source>building</source>
        <translation>Gebäude</translation>
    </message>
    <message>
        <source>fence</source>
        <translation>Zaun</translation>
    </message>
    <message>
        <source>other-structure</source>
        <translation>andere Struktur</translation>
    </message>
    <message>
        <source>lane-marking</source>
        <translation>Fahrbahnmarkierung</translation>
    </message>
    <message>
        <source>vegetation</source>
        <translation>Vegetation</translation>
    </message>
    <message>
        <source>trunk</source>
        <translation>Baumstamm</translation>
    </message>
    <message>
        <source>terrain</source>
        <translation>Gelände</translation>
    </message>
    <message>
        <source>pole</source>
        <translation>Mast</translation>
    </message>
    <message>
        <source>traffic-sign</source>
        <translation>Verkehrszeichen</translation>
    </message>
    <message>
        <source>other-object</source>
        <translation>anderes Objekt</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>bewegt</translation>
    </message>
    <message>
        <source>moving-car</source>
        <translation>bewegtes Auto</translation>
    </message>
    <message>
        <source>moving-bicyclist</source>
        <translation>bewegter Radfahrer</translation>
    </message>
    <message>
        <source>moving-person</source>
        <translation>bewegte Person</translation>
    </message>
    <message>
        <source>moving-motorcyclist</source>
        <translation>bewegter Motorradfahrer</translation>
    </message>
    <message>
        <source>moving-on-rails</source>
        <translation>bewegtes Schienenfahrzeug</translation>
    </message>
    <message>
        <source>moving-bus</source>
        <translation>bewegter Bus</translation>
    </message>
    <message>
        <source>moving-truck</source>
        <translation>bewegter Lastwagen</translation>
    </message>
    <message>
        <source>moving-other-vehicle</source>
        <translation>bewegtes anderes Fahrzeug</translation>
    </message>
</context>
<context>
    <name>LabelSet</name>
    <message>
        <source>ground truth</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>automatic</source>
        <translation>automatisch</translation>
    </message>
    <message>
        <source>3D-MiniNet</source>
        <translation>3D-MiniNet</translation>
    </message>
    <message>
        <source>manual</source>
        <translation>manuell</translation>
    </message>
    <message>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <source>by %1</source>
        <translation>von %1</translation>
    </message>
    <message>
        <source>created %1</source>
        <translation>angelegt %1</translation>
    </message>
    <message>
        <source>copy of set %1</source>
        <translation>Kopie von Satz %1</translation>
    </message>
    <message>
        <source>... and %1 more</source>
        <translation>… und %1 weitere</translation>
    </message>
    <message>
        <source>parameters:</source>
        <translation>Parameter:</translation>
    </message>
</context>
<context>
    <name>LabelerParameter</name>
    <message>
        <source>scans</source>
        <translation>Scans</translation>
    </message>
    <message>
        <source>points</source>
        <translation>Punkte</translation>
    </message>
    <message>
        <source>Voxel edge</source>
        <translation>Voxelkante</translation>
    </message>
    <message>
        <source>Undistort each sweep by its motion</source>
        <translation>Jede Umdrehung um ihre Bewegung entzerren</translation>
    </message>
    <message>
        <source>Free space from the whole sequence first (two passes)</source>
        <translation>Freiraum zuerst aus der ganzen Sequenz (zwei Durchläufe)</translation>
    </message>
    <message>
        <source>Block voxels behind range discontinuities</source>
        <translation>Voxel hinter Entfernungssprüngen sperren</translation>
    </message>
    <message>
        <source>Block the neighbours of occupied voxels</source>
        <translation>Nachbarn belegter Voxel sperren</translation>
    </message>
    <message>
        <source>Scans whose candidates count for a scan</source>
        <translation>Scans, deren Kandidaten für einen Scan zählen</translation>
    </message>
    <message>
        <source>Ground plane input: elevation below</source>
        <translation>Bodenebene: Elevation unter</translation>
    </message>
    <message>
        <source>Ground plane: inlier distance</source>
        <translation>Bodenebene: Abstand der Inlier</translation>
    </message>
    <message>
        <source>Ground growth: steepest slope</source>
        <translation>Bodenwachstum: steilste Neigung</translation>
    </message>
    <message>
        <source>Candidate clustering radius</source>
        <translation>Radius der Kandidaten-Cluster</translation>
    </message>
    <message>
        <source>Smallest seed cluster diameter</source>
        <translation>Kleinster Durchmesser eines Saat-Clusters</translation>
    </message>
    <message>
        <source>Range image segmentation angle</source>
        <translation>Segmentierungswinkel im Entfernungsbild</translation>
    </message>
    <message>
        <source>Share of candidate points a moving cluster needs</source>
        <translation>Anteil an Kandidatenpunkten, den ein bewegter Cluster braucht</translation>
    </message>
    <message>
        <source>Fewest points of a cluster</source>
        <translation>Wenigste Punkte eines Clusters</translation>
    </message>
    <message>
        <source>Closest range labelled</source>
        <translation>Kleinste markierte Entfernung</translation>
    </message>
    <message>
        <source>Farthest range labelled (0: from sensor and speed)</source>
        <translation>Größte markierte Entfernung (0: nach Sensor und Geschwindigkeit)</translation>
    </message>
    <message>
        <source>Refine the poses by registration</source>
        <translation>Posen durch Registrierung verfeinern</translation>
    </message>
    <message>
        <source>Ground plane: RANSAC iterations</source>
        <translation>Bodenebene: RANSAC-Iterationen</translation>
    </message>
    <message>
        <source>Keep voxels occupied in every scan as candidates</source>
        <translation>In jedem Scan belegte Voxel als Kandidaten behalten</translation>
    </message>
    <message>
        <source>Ceiling: lowest height above the sensor (0: off)</source>
        <translation>Decke: kleinste Höhe über dem Sensor (0: aus)</translation>
    </message>
    <message>
        <source>Ceiling: smallest elevation (0: off)</source>
        <translation>Decke: kleinste Elevation (0: aus)</translation>
    </message>
    <message>
        <source>Surface borders need candidate evidence</source>
        <translation>Flächenränder brauchen Kandidaten-Evidenz</translation>
    </message>
    <message>
        <source>Follow objects over time (tracks)</source>
        <translation>Objekte über die Zeit verfolgen (Spuren)</translation>
    </message>
    <message>
        <source>Tracks: how far back they are followed</source>
        <translation>Spuren: wie weit zurück sie verfolgt werden</translation>
    </message>
    <message>
        <source>Tracks: scans the speed is taken over</source>
        <translation>Spuren: Scans, über die die Geschwindigkeit gemessen wird</translation>
    </message>
    <message>
        <source>Tracks: smallest displacement that is motion</source>
        <translation>Spuren: kleinste Verschiebung, die als Bewegung gilt</translation>
    </message>
    <message>
        <source>Tracks: validated scans a track needs</source>
        <translation>Spuren: bestätigte Scans, die eine Spur braucht</translation>
    </message>
    <message>
        <source>Threads (0: all cores)</source>
        <translation>Threads (0: alle Kerne)</translation>
    </message>
    <message>
        <source>from the paper</source>
        <translation>aus der Veröffentlichung</translation>
    </message>
    <message>
        <source>beyond the paper</source>
        <translation>über die Veröffentlichung hinaus</translation>
    </message>
    <message>
        <source>execution</source>
        <translation>Ausführung</translation>
    </message>
    <message>
        <source>Tracks: standing still is static, even if validated</source>
        <translation>Spuren: Stillstand ist statisch, auch wenn bestätigt</translation>
    </message>
    <message>
        <source>Ground growth keeps near the fitted plane</source>
        <translation>Bodenwachstum bleibt nahe der angepassten Ebene</translation>
    </message>
    <message>
        <source>Validation leaves out points next to the ground</source>
        <translation>Validierung lässt Punkte neben dem Boden aus</translation>
    </message>
    <message>
        <source>Free space: scans holding points one free scan outweighs (0: off)</source>
        <translation>Freiraum: Scans mit Punkten, die ein freier Scan aufwiegt (0: aus)</translation>
    </message>
</context>
<context>
    <name>RecallByDistance</name>
    <message>
        <source>%1-%2 m %3</source>
        <translation>%1–%2 m %3</translation>
    </message>
</context>
<context>
    <name>TrajectoryDock</name>
    <message>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui</name>
    <message>
        <source>Review and correct labels of moving objects in LiDAR sequences</source>
        <translation>Markierungen bewegter Objekte in LiDAR-Sequenzen prüfen und korrigieren</translation>
    </message>
    <message>
        <source>Start the built-in demo</source>
        <translation>Die eingebaute Demo starten</translation>
    </message>
    <message>
        <source>Where to put the demo</source>
        <translation>Ablageort der Demo</translation>
    </message>
    <message>
        <source>Project file to open</source>
        <translation>Zu öffnende Projektdatei</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ColorLegend</name>
    <message>
        <source>unlabeled: outside the labeller&apos;s range, shown by intensity</source>
        <translation>unmarkiert: außerhalb der Reichweite der Markierung, nach Intensität gezeigt</translation>
    </message>
    <message>
        <source>no labels in the shown set for this scan</source>
        <translation>keine Markierungen des gezeigten Satzes für diesen Scan</translation>
    </message>
    <message>
        <source>low intensity</source>
        <translation>geringe Intensität</translation>
    </message>
    <message>
        <source>high (99th percentile of the scan)</source>
        <translation>hoch (99. Perzentil des Scans)</translation>
    </message>
    <message>
        <source>0 m</source>
        <translation>0 m</translation>
    </message>
    <message>
        <source>%1 m and more</source>
        <translation>%1 m und mehr</translation>
    </message>
    <message>
        <source>2 m below the sensor</source>
        <translation>2 m unter dem Sensor</translation>
    </message>
    <message>
        <source>3 m above the sensor</source>
        <translation>3 m über dem Sensor</translation>
    </message>
    <message>
        <source>choose a set under &apos;Compare with&apos; (label sets dock) to see where two sets differ</source>
        <translation>unter „Vergleichen mit“ (Sequenzen und Sätze) einen Satz wählen, um zu sehen, wo zwei Sätze sich unterscheiden</translation>
    </message>
    <message>
        <source>moving in both</source>
        <translation>in beiden bewegt</translation>
    </message>
    <message>
        <source>moving only in %1</source>
        <translation>nur in %1 bewegt</translation>
    </message>
    <message>
        <source>static in both</source>
        <translation>in beiden statisch</translation>
    </message>
    <message>
        <source>the shown set has no model probabilities: run 3D-MiniNet (Jobs menu) or show a 3D-MiniNet set</source>
        <translation>der gezeigte Satz hat keine Modellwahrscheinlichkeiten: 3D-MiniNet anwenden (Menü Aufgaben) oder einen 3D-MiniNet-Satz zeigen</translation>
    </message>
    <message>
        <source>static (0)</source>
        <translation>statisch (0)</translation>
    </message>
    <message>
        <source>moving (1); yellow: unsure</source>
        <translation>bewegt (1); gelb: unsicher</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ExportDialog</name>
    <message>
        <source>Export curated dataset</source>
        <translation>Kuratierten Datensatz exportieren</translation>
    </message>
    <message>
        <source>SemanticKITTI layout</source>
        <translation>SemanticKITTI-Struktur</translation>
    </message>
    <message>
        <source>DOALS indices.csv</source>
        <translation>DOALS indices.csv</translation>
    </message>
    <message>
        <source>PCD files with labels</source>
        <translation>PCD-Dateien mit Markierungen</translation>
    </message>
    <message>
        <source>Format</source>
        <translation>Format</translation>
    </message>
    <message>
        <source>Per sequence: newest manual, else automatic</source>
        <translation>Je Sequenz: neuester manueller, sonst automatischer</translation>
    </message>
    <message>
        <source>%1: %2 (sequence %3)</source>
        <translation>%1: %2 (Sequenz %3)</translation>
    </message>
    <message>
        <source>Label set</source>
        <translation>Markierungssatz</translation>
    </message>
    <message>
        <source>Only scans whose review is accepted</source>
        <translation>Nur Scans mit angenommener Prüfung</translation>
    </message>
    <message>
        <source>No split</source>
        <translation>Keine Aufteilung</translation>
    </message>
    <message>
        <source>Leave one location out</source>
        <translation>Je ein Ort zum Testen</translation>
    </message>
    <message>
        <source>One fold per sequence</source>
        <translation>Eine Aufteilung je Sequenz</translation>
    </message>
    <message>
        <source>Split</source>
        <translation>Aufteilung</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>no limit</source>
        <translation>unbegrenzt</translation>
    </message>
    <message>
        <source>Labels only from</source>
        <translation>Markierungen erst ab</translation>
    </message>
    <message>
        <source>up to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>Export into</source>
        <translation>Exportieren nach</translation>
    </message>
    <message>
        <source>Folder</source>
        <translation>Ordner</translation>
    </message>
    <message>
        <source>Replace the folder if it is not empty</source>
        <translation>Ordner ersetzen, wenn er nicht leer ist</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::HistoryDock</name>
    <message>
        <source>Edit history</source>
        <translation>Verlauf</translation>
    </message>
    <message>
        <source>&lt;original labels&gt;</source>
        <translation>&lt;ursprüngliche Markierungen&gt;</translation>
    </message>
    <message>
        <source>Every edit is saved in the project as you make it.</source>
        <translation>Jede Änderung wird sofort im Projekt gespeichert.</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::JobRunner</name>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::JobsDock</name>
    <message>
        <source>Background jobs</source>
        <translation>Aufgaben</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <source>starting</source>
        <translation>startet</translation>
    </message>
    <message>
        <source> · about %1 s left</source>
        <translation> · noch etwa %1 s</translation>
    </message>
    <message>
        <source>%1: %2 of %3%4 %5</source>
        <translation>%1: %2 von %3%4 %5</translation>
    </message>
    <message>
        <source>done: %1</source>
        <translation>fertig: %1</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>abgebrochen</translation>
    </message>
    <message>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::MainWindow</name>
    <message>
        <source>&amp;New project...</source>
        <translation>&amp;Neues Projekt …</translation>
    </message>
    <message>
        <source>&amp;Open project...</source>
        <translation>Projekt ö&amp;ffnen …</translation>
    </message>
    <message>
        <source>&amp;Add sequence...</source>
        <translation>Sequenz &amp;hinzufügen …</translation>
    </message>
    <message>
        <source>&amp;Export dataset...</source>
        <translation>Datensatz &amp;exportieren …</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <source>&amp;Undo</source>
        <translation>&amp;Rückgängig</translation>
    </message>
    <message>
        <source>&amp;Redo</source>
        <translation>&amp;Wiederholen</translation>
    </message>
    <message>
        <source>&amp;Settings...</source>
        <translation>&amp;Einstellungen …</translation>
    </message>
    <message>
        <source>Run &amp;labeler</source>
        <translation>&amp;Automatische Markierung starten</translation>
    </message>
    <message>
        <source>Next scan</source>
        <translation>Nächster Scan</translation>
    </message>
    <message>
        <source>Previous scan</source>
        <translation>Vorheriger Scan</translation>
    </message>
    <message>
        <source>Ten scans forward</source>
        <translation>Zehn Scans vor</translation>
    </message>
    <message>
        <source>Ten scans back</source>
        <translation>Zehn Scans zurück</translation>
    </message>
    <message>
        <source>First scan</source>
        <translation>Erster Scan</translation>
    </message>
    <message>
        <source>Last scan</source>
        <translation>Letzter Scan</translation>
    </message>
    <message>
        <source>Play / pause</source>
        <translation>Abspielen / Pause</translation>
    </message>
    <message>
        <source>Erase to static</source>
        <translation>Als statisch markieren</translation>
    </message>
    <message>
        <source>Label as moving</source>
        <translation>Als bewegt markieren</translation>
    </message>
    <message>
        <source>Open &amp;demo</source>
        <translation>&amp;Demo öffnen</translation>
    </message>
    <message>
        <source>&amp;Keyboard shortcuts</source>
        <translation>&amp;Tastenkürzel</translation>
    </message>
    <message>
        <source>&amp;About dynalabel</source>
        <translation>&amp;Über dynalabel</translation>
    </message>
    <message>
        <source>About dynalabel</source>
        <translation>Über dynalabel</translation>
    </message>
    <message>
        <source>&lt;b&gt;dynalabel&lt;/b&gt;&lt;br&gt;Automatic labels of moving objects in LiDAR sequences, their review and correction, curated dataset export.&lt;br&gt;Method: occupancy grid based detection with two-stage clustering (DOALS).</source>
        <translation>&lt;b&gt;dynalabel&lt;/b&gt;&lt;br&gt;Automatische Markierung bewegter Objekte in LiDAR-Sequenzen, ihre Prüfung und Korrektur, Export kuratierter Datensätze.&lt;br&gt;Verfahren: Erkennung über ein Belegungsgitter mit zweistufiger Clusterbildung (DOALS).</translation>
    </message>
    <message>
        <source>Navigate</source>
        <translation>Navigieren</translation>
    </message>
    <message>
        <source>Brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <source>Lasso</source>
        <translation>Lasso</translation>
    </message>
    <message>
        <source>Rectangle</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>Cluster pick</source>
        <translation>Cluster wählen</translation>
    </message>
    <message>
        <source>Tools</source>
        <translation>Werkzeuge</translation>
    </message>
    <message>
        <source> Brush radius </source>
        <translation> Pinselradius </translation>
    </message>
    <message>
        <source> Class </source>
        <translation> Klasse </translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source> Instance </source>
        <translation> Instanz </translation>
    </message>
    <message>
        <source>View</source>
        <translation>Ansicht</translation>
    </message>
    <message>
        <source> Colour </source>
        <translation> Farbe </translation>
    </message>
    <message>
        <source>Labels</source>
        <translation>Markierungen</translation>
    </message>
    <message>
        <source>Intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <source>Range</source>
        <translation>Entfernung</translation>
    </message>
    <message>
        <source>Height</source>
        <translation>Höhe</translation>
    </message>
    <message>
        <source>Difference of two sets</source>
        <translation>Unterschied zweier Sätze</translation>
    </message>
    <message>
        <source> Scans shown </source>
        <translation> Angezeigte Scans </translation>
    </message>
    <message>
        <source> Camera </source>
        <translation> Kamera </translation>
    </message>
    <message>
        <source>Orbit</source>
        <translation>Umkreisen</translation>
    </message>
    <message>
        <source>Top</source>
        <translation>Von oben</translation>
    </message>
    <message>
        <source>Follow sensor</source>
        <translation>Sensor folgen</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Timeline</source>
        <translation>Zeitleiste</translation>
    </message>
    <message>
        <source>Filters</source>
        <translation>Filter</translation>
    </message>
    <message>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <source>Height from</source>
        <translation>Höhe von</translation>
    </message>
    <message>
        <source>to</source>
        <translation>bis</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <source>Recent projects</source>
        <translation>Zuletzt geöffnete Projekte</translation>
    </message>
    <message>
        <source>&amp;Edit</source>
        <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
        <source>&amp;Tools</source>
        <translation>&amp;Werkzeuge</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <source>Hide classes</source>
        <translation>Klassen ausblenden</translation>
    </message>
    <message>
        <source>&amp;Jobs</source>
        <translation>Auf&amp;gaben</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <source>New project</source>
        <translation>Neues Projekt</translation>
    </message>
    <message>
        <source>dynalabel projects (*.dlproj)</source>
        <translation>dynalabel-Projekte (*.dlproj)</translation>
    </message>
    <message>
        <source>Open project</source>
        <translation>Projekt öffnen</translation>
    </message>
    <message>
        <source>Open or create a project first.</source>
        <translation>Bitte zuerst ein Projekt öffnen oder anlegen.</translation>
    </message>
    <message>
        <source>Add a sequence folder (SemanticKITTI or PCD)</source>
        <translation>Sequenzordner hinzufügen (SemanticKITTI oder PCD)</translation>
    </message>
    <message>
        <source>Location</source>
        <translation>Ort</translation>
    </message>
    <message>
        <source>Where was it recorded? (for dataset splits)</source>
        <translation>Wo wurde aufgenommen? (für die Aufteilung des Datensatzes)</translation>
    </message>
    <message>
        <source>Open or create a project before adding sequences.</source>
        <translation>Vor dem Hinzufügen von Sequenzen ein Projekt öffnen oder anlegen.</translation>
    </message>
    <message>
        <source>Choose a folder to export into.</source>
        <translation>Bitte einen Zielordner für den Export wählen.</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>Export</translation>
    </message>
    <message>
        <source>Open a project with a sequence first.</source>
        <translation>Bitte zuerst ein Projekt mit einer Sequenz öffnen.</translation>
    </message>
    <message>
        <source>Automatic labeler</source>
        <translation>Automatische Markierung</translation>
    </message>
    <message>
        <source>IoU review</source>
        <translation>IoU-Prüfung</translation>
    </message>
    <message>
        <source>Demo: simulating a crowd</source>
        <translation>Demo: Simulation einer Menschenmenge</translation>
    </message>
    <message>
        <source>dynalabel</source>
        <translation>dynalabel</translation>
    </message>
    <message>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <source>&amp;Train 3D-MiniNet...</source>
        <translation>3D-MiniNet &amp;trainieren …</translation>
    </message>
    <message>
        <source>Run 3D-&amp;MiniNet...</source>
        <translation>3D-&amp;MiniNet anwenden …</translation>
    </message>
    <message>
        <source>Compare L&amp;OAM trajectories</source>
        <translation>L&amp;OAM-Trajektorien vergleichen</translation>
    </message>
    <message>
        <source>LOAM map with dynamic points left out</source>
        <translation>LOAM-Karte mit ausgelassenen dynamischen Punkten</translation>
    </message>
    <message>
        <source>Open a project with labelled sequences first.</source>
        <translation>Bitte zuerst ein Projekt mit markierten Sequenzen öffnen.</translation>
    </message>
    <message>
        <source>Choose at least one label set to train on.</source>
        <translation>Bitte mindestens einen Markierungssatz zum Trainieren wählen.</translation>
    </message>
    <message>
        <source>Training 3D-MiniNet</source>
        <translation>3D-MiniNet wird trainiert</translation>
    </message>
    <message>
        <source>Run 3D-MiniNet</source>
        <translation>3D-MiniNet anwenden</translation>
    </message>
    <message>
        <source>3D-MiniNet models (*.pt)</source>
        <translation>3D-MiniNet-Modelle (*.pt)</translation>
    </message>
    <message>
        <source>3D-MiniNet inference</source>
        <translation>3D-MiniNet-Inferenz</translation>
    </message>
    <message>
        <source>LOAM and dynamic-aware LOAM</source>
        <translation>LOAM und dynamikbewusstes LOAM</translation>
    </message>
    <message>
        <source>LOAM</source>
        <translation>LOAM</translation>
    </message>
    <message>
        <source>Model probability</source>
        <translation>Modellwahrscheinlichkeit</translation>
    </message>
    <message>
        <source>Clear selection</source>
        <translation>Auswahl aufheben</translation>
    </message>
    <message>
        <source>Aggregate this many scans in the world frame, in the chosen colours</source>
        <translation>So viele Scans im Weltkoordinatensystem zusammen zeigen, in den gewählten Farben</translation>
    </message>
    <message>
        <source>The LOAM map with the dynamic points left out: View menu</source>
        <translation>Die LOAM-Karte ohne die dynamischen Punkte: Menü Ansicht</translation>
    </message>
    <message>
        <source>%1: starting</source>
        <translation>%1: startet</translation>
    </message>
    <message>
        <source>%1: %2 of %3</source>
        <translation>%1: %2 von %3</translation>
    </message>
    <message>
        <source>Run the &amp;starter model</source>
        <translation>&amp;Startmodell anwenden</translation>
    </message>
    <message>
        <source>Average models with each scan&apos;s mirror image</source>
        <translation>Modelle mit dem Spiegelbild jedes Scans mitteln</translation>
    </message>
    <message>
        <source>The model also runs on each scan mirrored and the two moving probabilities are averaged: steadier labels, 1.7 times the time</source>
        <translation>Das Modell läuft auch auf jedem gespiegelten Scan, und die beiden Bewegungswahrscheinlichkeiten werden gemittelt: ruhigere Labels, 1,7-fache Zeit</translation>
    </message>
    <message>
        <source>Fuse model labels over time</source>
        <translation>Modellmarkierungen über die Zeit fusionieren</translation>
    </message>
    <message>
        <source>Each point&apos;s moving probability is fused with its place&apos;s in the scans before and after, along the sequence&apos;s poses: fewer labels that flicker from scan to scan</source>
        <translation>Die Bewegungswahrscheinlichkeit jedes Punktes wird mit der seines Ortes in den vorherigen und folgenden Scans fusioniert, entlang der Posen der Sequenz: weniger Markierungen, die von Scan zu Scan flackern</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::OverviewDock</name>
    <message>
        <source>Project overview</source>
        <translation>Projektübersicht</translation>
    </message>
    <message>
        <source>Sequence</source>
        <translation>Sequenz</translation>
    </message>
    <message>
        <source>Label set</source>
        <translation>Markierungssatz</translation>
    </message>
    <message>
        <source>Mean IoU</source>
        <translation>Mittlerer IoU</translation>
    </message>
    <message>
        <source>Pooled IoU</source>
        <translation>Gesamter IoU</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Präzision</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>Trefferquote</translation>
    </message>
    <message>
        <source>Accepted</source>
        <translation>Angenommen</translation>
    </message>
    <message>
        <source>Rejected</source>
        <translation>Abgelehnt</translation>
    </message>
    <message>
        <source>To do</source>
        <translation>Offen</translation>
    </message>
    <message>
        <source>To look at</source>
        <translation>Anzusehen</translation>
    </message>
    <message>
        <source>Scans not accepted yet, the worst IoU first</source>
        <translation>Noch nicht angenommene Scans, der schlechteste IoU zuerst</translation>
    </message>
    <message>
        <source>%1 scans</source>
        <translation>%1 Scans</translation>
    </message>
    <message>
        <source>Recall by distance</source>
        <translation>Trefferquote nach Entfernung</translation>
    </message>
    <message>
        <source>Recall of the points in each band of distance from the sensor: whether what the labels miss lies near the sensor or far from it</source>
        <translation>Trefferquote der Punkte in jedem Entfernungsband vom Sensor: ob das, was die Labels verfehlen, nahe am Sensor oder weit entfernt liegt</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::PointCloudView</name>
    <message>
        <source>cluster pick</source>
        <translation>Cluster gewählt</translation>
    </message>
    <message>
        <source>brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <source>lasso</source>
        <translation>Lasso</translation>
    </message>
    <message>
        <source>rectangle</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>%1: %2 points to %3 in %4 scans</source>
        <translation>%1: %2 Punkte zu %3 in %4 Scans</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ProjectSession</name>
    <message>
        <source>Scan %1 is shown as recorded, not deskewed: %2</source>
        <translation>Scan %1 wird wie aufgezeichnet gezeigt, nicht entzerrt: %2</translation>
    </message>
    <message numerus="yes">
        <source>%1: %n point(s) to %2 in scan %3</source>
        <translation>
            <numerusform>%1: %n Punkt zu %2 in Scan %3</numerusform>
            <numerusform>%1: %n Punkte zu %2 in Scan %3</numerusform>
        </translation>
    </message>
    <message>
        <source>The IoU of the edited scans could not be recounted: %1</source>
        <translation>Die IoU der geänderten Scans konnte nicht neu gezählt werden: %1</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::RangeImageView</name>
    <message>
        <source>No scan loaded</source>
        <translation>Kein Scan geladen</translation>
    </message>
    <message>
        <source>cluster pick</source>
        <translation>Cluster gewählt</translation>
    </message>
    <message>
        <source>ground</source>
        <translation>Boden</translation>
    </message>
    <message>
        <source>ceiling</source>
        <translation>Decke</translation>
    </message>
    <message>
        <source>candidate</source>
        <translation>Kandidat</translation>
    </message>
    <message>
        <source>not a candidate</source>
        <translation>kein Kandidat</translation>
    </message>
    <message>
        <source>ring %1, column %2 · range %3 m · %4 · instance %5%6</source>
        <translation>Ring %1, Spalte %2 · Entfernung %3 m · %4 · Instanz %5%6</translation>
    </message>
    <message>
        <source> · %1</source>
        <translation> · %1</translation>
    </message>
    <message>
        <source>brush</source>
        <translation>Pinsel</translation>
    </message>
    <message>
        <source>lasso</source>
        <translation>Lasso</translation>
    </message>
    <message>
        <source>rectangle</source>
        <translation>Rechteck</translation>
    </message>
    <message>
        <source>moving probability %1</source>
        <translation>Bewegungswahrscheinlichkeit %1</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ReviewDock</name>
    <message>
        <source>to do</source>
        <translation>offen</translation>
    </message>
    <message>
        <source>in review</source>
        <translation>in Prüfung</translation>
    </message>
    <message>
        <source>accepted</source>
        <translation>angenommen</translation>
    </message>
    <message>
        <source>rejected</source>
        <translation>abgelehnt</translation>
    </message>
    <message>
        <source>IoU review</source>
        <translation>IoU-Prüfung</translation>
    </message>
    <message>
        <source>against</source>
        <translation>gegen</translation>
    </message>
    <message>
        <source>Compute</source>
        <translation>Berechnen</translation>
    </message>
    <message>
        <source>Scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <source>IoU</source>
        <translation>IoU</translation>
    </message>
    <message>
        <source>Precision</source>
        <translation>Präzision</translation>
    </message>
    <message>
        <source>Recall</source>
        <translation>Trefferquote</translation>
    </message>
    <message>
        <source>Review</source>
        <translation>Prüfung</translation>
    </message>
    <message>
        <source>Comment on this scan</source>
        <translation>Kommentar zu diesem Scan</translation>
    </message>
    <message>
        <source>Accept</source>
        <translation>Annehmen</translation>
    </message>
    <message>
        <source>Reject</source>
        <translation>Ablehnen</translation>
    </message>
    <message>
        <source>In review</source>
        <translation>In Prüfung</translation>
    </message>
    <message>
        <source>Scan %1: %2</source>
        <translation>Scan %1: %2</translation>
    </message>
    <message>
        <source>pooled IoU %1, precision %2, recall %3</source>
        <translation>gesamter IoU %1, Präzision %2, Trefferquote %3</translation>
    </message>
    <message>
        <source>mean IoU %1 over %2 scans · %3</source>
        <translation>mittlerer IoU %1 über %2 Scans · %3</translation>
    </message>
    <message>
        <source>IoU per scan</source>
        <translation>IoU je Scan</translation>
    </message>
    <message>
        <source>scan</source>
        <translation>Scan</translation>
    </message>
    <message>
        <source>Unsure %</source>
        <translation>Unsicher %</translation>
    </message>
    <message>
        <source>Model sets: share of points with a moving probability between 0.25 and 0.75</source>
        <translation>Modellsätze: Anteil der Punkte mit einer Bewegungswahrscheinlichkeit zwischen 0,25 und 0,75</translation>
    </message>
    <message>
        <source>Nothing to review yet: run the labeller, then compute the IoU.</source>
        <translation>Noch nichts zu prüfen: automatisch markieren, dann den IoU berechnen.</translation>
    </message>
    <message>
        <source>Doubt</source>
        <translation>Zweifel</translation>
    </message>
    <message>
        <source>Why</source>
        <translation>Warum</translation>
    </message>
    <message>
        <source>The labeller&apos;s own doubt: objects near the candidate threshold, tracks that flip between moving and static, disagreement with a 3D-MiniNet set (sort to review the most doubtful first)</source>
        <translation>Der eigene Zweifel der Markierung: Objekte nahe der Kandidatenschwelle, Spuren, die zwischen bewegt und statisch wechseln, Abweichung von einem 3D-MiniNet-Satz (sortieren, um die zweifelhaftesten zuerst zu prüfen)</translation>
    </message>
    <message numerus="yes">
        <source>%n object(s) near the candidate threshold</source>
        <translation>
            <numerusform>%n Objekt nahe der Kandidatenschwelle</numerusform>
            <numerusform>%n Objekte nahe der Kandidatenschwelle</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n track(s) flip</source>
        <translation>
            <numerusform>%n Spur wechselt</numerusform>
            <numerusform>%n Spuren wechseln</numerusform>
        </translation>
    </message>
    <message>
        <source>the model disagrees on %1 % of points</source>
        <translation>das Modell weicht bei %1 % der Punkte ab</translation>
    </message>
    <message>
        <source>; </source>
        <translation>; </translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ScoreStrip</name>
    <message>
        <source>IoU per scan (red: low, green: high) and review status; click to jump</source>
        <translation>IoU je Scan (rot: niedrig, grün: hoch) und Prüfstatus; Klick springt zum Scan</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::SetsDock</name>
    <message>
        <source>Sequences and label sets</source>
        <translation>Sequenzen und Sätze</translation>
    </message>
    <message>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <source>Kind</source>
        <translation>Art</translation>
    </message>
    <message>
        <source>Id</source>
        <translation>Nr.</translation>
    </message>
    <message>
        <source>Double-click a label set to show it; a sequence to open it</source>
        <translation>Doppelklick zeigt einen Markierungssatz an bzw. öffnet eine Sequenz</translation>
    </message>
    <message>
        <source>Compare with:</source>
        <translation>Vergleichen mit:</translation>
    </message>
    <message>
        <source>Add sequence...</source>
        <translation>Sequenz hinzufügen …</translation>
    </message>
    <message>
        <source>Run labeler</source>
        <translation>Automatisch markieren</translation>
    </message>
    <message>
        <source>(nothing)</source>
        <translation>(nichts)</translation>
    </message>
    <message>
        <source>%1 scans</source>
        <translation>%1 Scans</translation>
    </message>
    <message>
        <source>%1 (shown)</source>
        <translation>%1 (angezeigt)</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::SettingsDialog</name>
    <message>
        <source>Settings</source>
        <translation>Einstellungen</translation>
    </message>
    <message>
        <source>Your name (recorded with edits and reviews)</source>
        <translation>Ihr Name (wird bei Änderungen und Prüfungen gespeichert)</translation>
    </message>
    <message>
        <source>System language</source>
        <translation>Systemsprache</translation>
    </message>
    <message>
        <source>Language (after a restart)</source>
        <translation>Sprache (nach einem Neustart)</translation>
    </message>
    <message>
        <source>Point size in the 3D view</source>
        <translation>Punktgröße in der 3D-Ansicht</translation>
    </message>
    <message>
        <source>Labeler parameters (defaults from the paper):</source>
        <translation>Parameter der automatischen Markierung (Vorgaben aus der Veröffentlichung):</translation>
    </message>
    <message>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <source>Value</source>
        <translation>Wert</translation>
    </message>
    <message>
        <source>Invalid parameter</source>
        <translation>Ungültiger Parameter</translation>
    </message>
    <message>
        <source>Unit</source>
        <translation>Einheit</translation>
    </message>
    <message>
        <source>Source</source>
        <translation>Herkunft</translation>
    </message>
    <message>
        <source>%1 in labeler.json</source>
        <translation>%1 in labeler.json</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::ShortcutsDialog</name>
    <message>
        <source>Keyboard shortcuts</source>
        <translation>Tastenkürzel</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <source>Shortcut</source>
        <translation>Kürzel</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::TimelineWidget</name>
    <message>
        <source>First scan (Home)</source>
        <translation>Erster Scan (Pos1)</translation>
    </message>
    <message>
        <source>Previous scan (Left)</source>
        <translation>Vorheriger Scan (Links)</translation>
    </message>
    <message>
        <source>Play / pause at 10 Hz (Space)</source>
        <translation>Abspielen / Pause mit 10 Hz (Leertaste)</translation>
    </message>
    <message>
        <source>Next scan (Right)</source>
        <translation>Nächster Scan (Rechts)</translation>
    </message>
    <message>
        <source>Last scan (End)</source>
        <translation>Letzter Scan (Ende)</translation>
    </message>
    <message>
        <source>no sequence</source>
        <translation>keine Sequenz</translation>
    </message>
    <message>
        <source>scan %1 of 0–%2</source>
        <translation>Scan %1 von 0–%2</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::TrackDock</name>
    <message>
        <source>Tracks</source>
        <translation>Spuren</translation>
    </message>
    <message>
        <source>Track</source>
        <translation>Spur</translation>
    </message>
    <message>
        <source>Points here</source>
        <translation>Punkte hier</translation>
    </message>
    <message>
        <source>Here</source>
        <translation>Hier</translation>
    </message>
    <message>
        <source>Moving in</source>
        <translation>Bewegt in</translation>
    </message>
    <message>
        <source>State changes</source>
        <translation>Wechsel</translation>
    </message>
    <message>
        <source>Scans</source>
        <translation>Scans</translation>
    </message>
    <message>
        <source>How often the labeller&apos;s moving/static call changes along the track: worth a look</source>
        <translation>Wie oft die Markierung entlang der Spur zwischen bewegt und statisch wechselt: einen Blick wert</translation>
    </message>
    <message>
        <source>Preview along the track</source>
        <translation>Vorschau entlang der Spur</translation>
    </message>
    <message>
        <source>The target class for the selected object in every scan the labeller followed it in</source>
        <translation>Die Zielklasse für das gewählte Objekt in jedem Scan, in dem die Markierung es verfolgt hat</translation>
    </message>
    <message>
        <source>Apply</source>
        <translation>Anwenden</translation>
    </message>
    <message>
        <source>The shown set has no tracks (run the labeller with tracks on).</source>
        <translation>Der gezeigte Satz hat keine Spuren (automatisch markieren mit eingeschalteten Spuren).</translation>
    </message>
    <message>
        <source>moving</source>
        <translation>bewegt</translation>
    </message>
    <message>
        <source>static</source>
        <translation>statisch</translation>
    </message>
    <message>
        <source>%1 of %2 scans</source>
        <translation>%1 von %2 Scans</translation>
    </message>
    <message>
        <source>%1–%2</source>
        <translation>%1–%2</translation>
    </message>
    <message numerus="yes">
        <source>%n track(s) in scan %1</source>
        <translation>
            <numerusform>%n Spur in Scan %1</numerusform>
            <numerusform>%n Spuren in Scan %1</numerusform>
        </translation>
    </message>
    <message>
        <source>Select an object on a track first (click a row, or paint it).</source>
        <translation>Zuerst ein Objekt auf einer Spur wählen (eine Zeile anklicken oder es bemalen).</translation>
    </message>
    <message>
        <source>Track %1 is %2 in every scan already.</source>
        <translation>Spur %1 ist schon in jedem Scan %2.</translation>
    </message>
    <message>
        <source>Track %1: %2 points to %3 in %4 scans (%5–%6). Apply to change them.</source>
        <translation>Spur %1: %2 Punkte zu %3 in %4 Scans (%5–%6). Mit Anwenden ändern.</translation>
    </message>
    <message>
        <source>track %1: %2 points to %3 in %4 scans</source>
        <translation>Spur %1: %2 Punkte zu %3 in %4 Scans</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::TrainDialog</name>
    <message>
        <source>Train 3D-MiniNet</source>
        <translation>3D-MiniNet trainieren</translation>
    </message>
    <message>
        <source>%1 #%2 (%3, sequence %4 at %5)</source>
        <translation>%1 #%2 (%3, Sequenz %4 in %5)</translation>
    </message>
    <message>
        <source>no location</source>
        <translation>ohne Ort</translation>
    </message>
    <message>
        <source>Train on</source>
        <translation>Trainieren mit</translation>
    </message>
    <message>
        <source>Validate on (held out)</source>
        <translation>Validieren mit (zurückgehalten)</translation>
    </message>
    <message>
        <source>small (1.1 M parameters)</source>
        <translation>small (1,1 Mio. Parameter)</translation>
    </message>
    <message>
        <source>tiny (0.45 M parameters)</source>
        <translation>tiny (0,45 Mio. Parameter)</translation>
    </message>
    <message>
        <source>full (3.9 M parameters)</source>
        <translation>full (3,9 Mio. Parameter)</translation>
    </message>
    <message>
        <source>Variant</source>
        <translation>Variante</translation>
    </message>
    <message>
        <source>Epochs</source>
        <translation>Epochen</translation>
    </message>
    <message>
        <source>Browse...</source>
        <translation>Durchsuchen …</translation>
    </message>
    <message>
        <source>Model file</source>
        <translation>Modelldatei</translation>
    </message>
    <message>
        <source>3D-MiniNet models (*.pt)</source>
        <translation>3D-MiniNet-Modelle (*.pt)</translation>
    </message>
    <message>
        <source>Train</source>
        <translation>Trainieren</translation>
    </message>
    <message>
        <source>random weights</source>
        <translation>zufällige Gewichte</translation>
    </message>
    <message>
        <source>Start from model</source>
        <translation>Ausgangsmodell wählen</translation>
    </message>
    <message>
        <source>Start from</source>
        <translation>Ausgehend von</translation>
    </message>
    <message>
        <source>Compare each scan with earlier ones</source>
        <translation>Jeden Scan mit früheren vergleichen</translation>
    </message>
    <message>
        <source>Adds the range residuals against earlier scans (aligned by the poses) to the network&apos;s input: it then tells parked from driving cars and standing from walking people, which one scan cannot. The sequences need poses.</source>
        <translation>Gibt dem Netz zusätzlich die Entfernungsresiduen gegenüber früheren Scans (über die Posen ausgerichtet): So unterscheidet es parkende von fahrenden Autos und stehende von gehenden Menschen, was ein einzelner Scan nicht kann. Die Sequenzen brauchen Posen.</translation>
    </message>
    <message>
        <source>Input</source>
        <translation>Eingabe</translation>
    </message>
    <message>
        <source>automatic (the starting model&apos;s, else ranks within each scan)</source>
        <translation>automatisch (wie im Ausgangsmodell, sonst Rang innerhalb jedes Scans)</translation>
    </message>
    <message>
        <source>ranks within each scan (any sensor&apos;s units)</source>
        <translation>Rang innerhalb jedes Scans (für die Einheiten jedes Sensors)</translation>
    </message>
    <message>
        <source>none (for training on simulated scans)</source>
        <translation>keine (für das Training auf simulierten Scans)</translation>
    </message>
    <message>
        <source>A simulator&apos;s reflectances are made up: a network that learnt them calls real ground moving. Train on simulated scans without intensity. Fine-tuning must feed intensity as the starting model was fed it.</source>
        <translation>Die Reflektivitäten eines Simulators sind erfunden: Ein Netz, das sie gelernt hat, hält echten Boden für bewegt. Auf simulierten Scans ohne Intensität trainieren. Beim Feintuning muss die Intensität so zugeführt werden wie beim Ausgangsmodell.</translation>
    </message>
    <message>
        <source>Intensity</source>
        <translation>Intensität</translation>
    </message>
    <message>
        <source>Re-project crops for the sensor height jitter</source>
        <translation>Ausschnitte für die variierte Sensorhöhe neu projizieren</translation>
    </message>
    <message>
        <source>The height augmentation then shows each crop as a sensor higher or lower would see it: points move to the ring of their new elevation and a pixel sees its nearest return, not only every point lower or higher. The starter models were trained so: it raised their IoU on real KITTI scans.</source>
        <translation>Die Höhen-Augmentierung zeigt dann jeden Ausschnitt so, wie ihn ein höherer oder tieferer Sensor sähe: Punkte wandern in den Ring ihres neuen Höhenwinkels, und ein Pixel sieht seinen nächsten Rückstrahl, statt dass nur jeder Punkt tiefer oder höher liegt. Die Startmodelle wurden so trainiert: Es hob ihre IoU auf echten KITTI-Scans.</translation>
    </message>
    <message>
        <source>Augmentation</source>
        <translation>Augmentierung</translation>
    </message>
    <message>
        <source>Starter model</source>
        <translation>Startmodell</translation>
    </message>
    <message>
        <source>The model that ships with dynalabel (tiny: the variant is set to match): the one that compares scans when each scan is compared with earlier ones, else the one that sees each scan alone.</source>
        <translation>Das Modell, das mit dynalabel ausgeliefert wird (tiny: die Variante wird passend gesetzt): das, das Scans vergleicht, wenn jeder Scan mit früheren verglichen wird, sonst das, das jeden Scan für sich sieht.</translation>
    </message>
    <message>
        <source>Keep the epoch that validated best</source>
        <translation>Die Epoche behalten, die am besten validierte</translation>
    </message>
    <message>
        <source>The model file then holds the weights of the epoch with the highest validation IoU instead of the last epoch&apos;s: the validation IoU of a training on automatic labels moves from epoch to epoch. Needs label sets to validate on.</source>
        <translation>Die Modelldatei enthält dann die Gewichte der Epoche mit der höchsten Validierungs-IoU statt derer der letzten Epoche: Die Validierungs-IoU eines Trainings auf automatischen Labels schwankt von Epoche zu Epoche. Braucht Label-Sets zum Validieren.</translation>
    </message>
    <message>
        <source>Weights written</source>
        <translation>Geschriebene Gewichte</translation>
    </message>
</context>
<context>
    <name>dynalabel::ui::TrajectoryDock</name>
    <message>
        <source>Trajectories</source>
        <translation>Trajektorien</translation>
    </message>
    <message>
        <source>Top view</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <source>Relative error</source>
        <translation>Relativer Fehler</translation>
    </message>
    <message>
        <source>Trajectory</source>
        <translation>Trajektorie</translation>
    </message>
    <message>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <source>Rel. translation %</source>
        <translation>Rel. Translation %</translation>
    </message>
    <message>
        <source>Rel. rotation °/m</source>
        <translation>Rel. Rotation °/m</translation>
    </message>
    <message>
        <source>ATE RMSE m</source>
        <translation>ATE RMSE m</translation>
    </message>
    <message>
        <source>Jump at mapping m</source>
        <translation>Sprung beim Kartenabgleich m</translation>
    </message>
    <message>
        <source>Other steps m</source>
        <translation>Übrige Schritte m</translation>
    </message>
    <message>
        <source>Run LOAM and dynamic-aware LOAM</source>
        <translation>LOAM und dynamikbewusstes LOAM ausführen</translation>
    </message>
    <message>
        <source>Sensor path, top view (x, y in metres)</source>
        <translation>Sensorpfad, Draufsicht (x, y in Metern)</translation>
    </message>
    <message>
        <source>Relative translational error per segment length</source>
        <translation>Relativer Translationsfehler je Segmentlänge</translation>
    </message>
    <message>
        <source>Ground truth</source>
        <translation>Referenz</translation>
    </message>
    <message>
        <source>translation error %</source>
        <translation>Translationsfehler %</translation>
    </message>
    <message>
        <source>Dynamic-aware LOAM: %1 % less relative translational error than LOAM.</source>
        <translation>Dynamikbewusstes LOAM: %1 % weniger relativer Translationsfehler als LOAM.</translation>
    </message>
    <message>
        <source>No trajectories yet: run the comparison.</source>
        <translation>Noch keine Trajektorien: den Vergleich ausführen.</translation>
    </message>
    <message>
        <source>Deskew passes:</source>
        <translation>Entzerrungsdurchläufe:</translation>
    </message>
    <message>
        <source>1: online LOAM, each sweep undistorted at the velocity of the one before. More: the recorded sequence is run again, undistorting each sweep by the motion the pass before estimated over it (more accurate, each pass as slow as the first).</source>
        <translation>1: Online-LOAM, jeder Umlauf mit der Geschwindigkeit des vorigen entzerrt. Mehr: Die aufgezeichnete Sequenz wird erneut durchlaufen und jeder Umlauf mit der Bewegung entzerrt, die der vorige Durchlauf für ihn geschätzt hat (genauer, jeder Durchlauf so langsam wie der erste).</translation>
    </message>
</context>
</TS>
