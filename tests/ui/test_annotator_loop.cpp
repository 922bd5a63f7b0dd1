// The annotator's correction loop (issue: see what you did, keep the review): on a small
// simulated crowd labelled and evaluated through the CLI, the GUI keeps the review across the
// first edit, shows painted points in their new label, says what each edit did, explains every
// colour mode, shows only what the user asked for, reopens where the user left, and fits in
// German. Runs under Xvfb like the other widget tests.
#include <QAction>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabBar>
#include <QTableWidget>
#include <QToolBar>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <map>
#include <set>

#include "core/pipeline/labeller_doubt.hpp"
#include "core/store/project.hpp"
#include "tests/support/test_support.hpp"
#include "tests/ui/gui_test_support.hpp"
#include "ui/app_settings.hpp"
#include "ui/class_names.hpp"
#include "ui/dialogs/settings_dialog.hpp"
#include "ui/jobs/job_runner.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/overview_dock.hpp"
#include "ui/panels/review_dock.hpp"
#include "ui/panels/track_dock.hpp"
#include "ui/panels/trajectory_dock.hpp"
#include "ui/session/project_session.hpp"
#include "ui/translations.hpp"
#include "ui/views/color_legend.hpp"
#include "ui/views/point_cloud_view.hpp"

using namespace dynalabel;
using namespace dynalabel::ui;

class AnnotatorLoopTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<test::TempDir> dir_;
  std::unique_ptr<MainWindow> window_;
  QString project_;
  std::int64_t auto_set_ = 0, truth_set_ = 0;

  store::Project& project() { return window_->session().project(); }

  std::size_t staticPoint() { return test::staticPoint(window_->session(), 12.0f); }

  /// Paints a short brush stroke on `point` of the shown scan in the range image.
  void brush(std::size_t point) {
    window_->setTool(Tool::Brush);
    const auto data = window_->session().scanData();
    const QPoint at = window_->rangeView()
                          ->widgetPosition(data->scan.ring[point], data->scan.column[point])
                          .toPoint();
    QTest::mousePress(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseMove(window_->rangeView(), at + QPoint(2, 0));
    QTest::mouseRelease(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at + QPoint(2, 0));
    window_->setTool(Tool::Navigate);
  }

  void openWindow() {
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(window_->openProject(project_));
  }

  QTableWidget* iouTable() { return window_->reviewDock()->findChild<QTableWidget*>("iouTable"); }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    qApp->setProperty("dynalabel.testing", true);
    AppSettings::setDemoShown(true);
    dir_ = std::make_unique<test::TempDir>();
    const auto sim = test::runJson(
        {"simulate", "--out", (*dir_ / "sim").string(), "--scans", "12", "--seed", "21", "--json"});
    const std::string sequence = sim["sequence"].get<std::string>();
    project_ = QString::fromStdString((*dir_ / "loop.dlproj").string());
    test::runJson({"import", sequence, "--project", project_.toStdString(), "--labels-as",
                   "ground_truth", "--json"});
    test::runJson({"label", sequence, "--project", project_.toStdString(), "--json"});
    {
      store::Project p(project_.toStdString(), store::Project::Mode::Open);
      for (const auto& s : p.labelSets()) {
        if (s.kind == store::LabelSetKind::Auto) auto_set_ = s.id;
        if (s.kind == store::LabelSetKind::GroundTruth) truth_set_ = s.id;
      }
    }
    QVERIFY(auto_set_ > 0 && truth_set_ > 0);
    test::runJson({"eval", "--project", project_.toStdString(), "--pred-set",
                   std::to_string(auto_set_), "--gt-set", std::to_string(truth_set_), "--json"});
    openWindow();
    QTRY_COMPARE(window_->reviewDock()->rows(), 12);
  }

  void theFirstEditKeepsTheReviewAndRecountsOnlyTheEditedScan() {
    auto& session = window_->session();
    session.setScan(2);
    window_->reviewDock()->findChild<QPushButton*>("accept")->click();
    QSignalSpy scores(window_->reviewDock(), &ReviewDock::scoresChanged);
    const auto before = project().metrics(auto_set_, truth_set_);
    session.setScan(4);
    const std::size_t point = staticPoint();
    QVERIFY(point > 0);
    brush(point);
    QVERIFY(session.editSet().has_value());
    const std::int64_t manual = *session.editSet();
    QVERIFY(manual != auto_set_);
    // The dock shows the new set with every row, the accepted scan still accepted.
    QCOMPARE(window_->reviewDock()->predSet(), manual);
    QCOMPARE(window_->reviewDock()->rows(), 12);
    bool found_accepted = false;
    for (int row = 0; row < iouTable()->rowCount(); ++row)
      if (iouTable()->item(row, 0)->data(Qt::UserRole).toLongLong() == 2)
        found_accepted = iouTable()->item(row, 4)->text() == ReviewDock::tr("accepted");
    QVERIFY(found_accepted);
    // The timeline keeps its colours: every scan has a score.
    QVERIFY(!scores.isEmpty());
    const auto last = scores.last().first().value<std::vector<double>>();
    QCOMPARE(std::count_if(last.begin(), last.end(), [](double v) { return !std::isnan(v); }), 12);
    // Only scan 4 was recounted: the painted static points are false positives there now.
    const auto after = project().metrics(manual, truth_set_);
    QCOMPARE(after.size(), before.size());
    for (std::size_t k = 0; k + 1 < after.size(); ++k) {
      if (*after[k].scan == 4) {
        QVERIFY2(after[k].fp > before[k].fp,
                 qPrintable(QString("fp %1 -> %2").arg(before[k].fp).arg(after[k].fp)));
      } else {
        QCOMPARE(after[k].tp, before[k].tp);
        QCOMPARE(after[k].fp, before[k].fp);
      }
    }
    QCOMPARE(after.back().fp, before.back().fp + (after[4].fp - before[4].fp));
    // Undo counts it again, back to the automatic labels' figures.
    session.undoStack()->undo();
    QCOMPARE(project().metrics(manual, truth_set_)[4].fp, before[4].fp);
    session.undoStack()->redo();
  }

  void theReviewRanksScansByTheLabellersDoubtWithTheReason() {
    const auto expected = pipeline::labellerDoubt(project(), auto_set_, std::nullopt);
    QCOMPARE(expected.size(), std::size_t{12});
    auto* table = iouTable();
    QCOMPARE(table->rowCount(), 12);
    double most = 0.0;
    bool some_reason = false;
    for (int row = 0; row < table->rowCount(); ++row) {
      const auto scan =
          static_cast<std::size_t>(table->item(row, 0)->data(Qt::UserRole).toLongLong());
      QVERIFY(table->item(row, 6));
      QCOMPARE(table->item(row, 6)->data(Qt::UserRole).toDouble(), expected[scan].score());
      most = std::max(most, expected[scan].score());
      if (table->item(row, 7) && !table->item(row, 7)->text().isEmpty()) some_reason = true;
    }
    QVERIFY2(some_reason && most > 0.0, "the crowd leaves the labeller some doubt somewhere");
    table->sortItems(6, Qt::DescendingOrder);  // what a click on the header does
    QCOMPARE(table->item(0, 6)->data(Qt::UserRole).toDouble(), most);
    table->sortItems(1, Qt::AscendingOrder);
  }

  void paintedPointsShowTheirLabelAndEscapeClearsASelection() {
    auto& session = window_->session();
    session.setScan(5);
    const std::size_t point = staticPoint();
    QVERIFY(point > 0);
    brush(point);
    QVERIFY(label::isMoving(session.labels()[point]));
    QVERIFY(session.selection().empty());  // not hidden under the selection's yellow
    const auto data = session.scanData();
    const QPoint at = window_->rangeView()
                          ->widgetPosition(data->scan.ring[point], data->scan.column[point])
                          .toPoint();
    const QColor shown = window_->rangeView()->grab().toImage().pixelColor(at);
    QVERIFY2(shown.red() > 150 && shown.green() < 110 && shown.blue() < 110,
             qPrintable(shown.name()));  // the moving red, not yellow (255, 230, 0)
    Selection s;
    s.add(std::vector<std::uint32_t>{static_cast<std::uint32_t>(point)});
    session.setSelection(s);
    QVERIFY(!session.selection().empty());
    window_->findChild<QAction*>("clearSelection")->trigger();
    QVERIFY(session.selection().empty());
    QCOMPARE(window_->findChild<QAction*>("clearSelection")->shortcut(),
             QKeySequence(Qt::Key_Escape));
  }

  void historyEntriesSayWhatTheEditDid() {
    const auto history = project().history(*window_->session().editSet());
    QVERIFY(!history.empty());
    const QString text = QString::fromStdString(history.back().description);
    QVERIFY2(text.contains("brush") && text.contains("point") &&
                 text.contains(className(label::kMoving)) && text.contains("scan 5"),
             qPrintable(text));
    QVERIFY(window_->session()
                .undoStack()
                ->text(window_->session().undoStack()->index() - 1)
                .contains("point"));
  }

  void choosingASetToCompareWithShowsTheDifference() {
    auto* compare = window_->findChild<QComboBox*>("compareSet");
    auto* mode = window_->findChild<QComboBox*>("colorMode");
    QVERIFY(compare && mode);
    QCOMPARE(static_cast<ColorMode>(mode->currentData().toInt()), ColorMode::Labels);
    compare->setCurrentIndex(compare->findData(static_cast<qlonglong>(auto_set_)));
    QCOMPARE(static_cast<ColorMode>(mode->currentData().toInt()), ColorMode::Difference);
    const Legend& legend = window_->legend()->legend();
    QCOMPARE(static_cast<int>(legend.swatches.size()), 4);
    QVERIFY(legend.swatches[2].text.contains(QString("%1:").arg(auto_set_)));
    // Its tooltip tells the set's parameters.
    QVERIFY(compare->itemData(compare->currentIndex(), Qt::ToolTipRole)
                .toString()
                .contains("voxel_size_m"));
    compare->setCurrentIndex(0);  // (nothing)
    window_->setColorMode(ColorMode::Labels);
  }

  void everyColourModeHasALegend() {
    for (const ColorMode m : {ColorMode::Labels, ColorMode::Intensity, ColorMode::Range,
                              ColorMode::Height, ColorMode::Difference, ColorMode::Probability}) {
      window_->setColorMode(m);
      const Legend& l = window_->legend()->legend();
      QVERIFY2(!l.swatches.empty() || !l.ramp.empty() || !l.note.isEmpty(),
               qPrintable(QString::number(static_cast<int>(m))));
      QVERIFY(!window_->legend()->toolTip().isEmpty());
    }
    window_->setColorMode(ColorMode::Labels);
    QVERIFY(window_->legend()->legend().swatches.size() >= 2);  // static and moving at least
    // Without a model set the probability mode says why it is grey; without a second set the
    // difference says what to choose.
    QVERIFY(legendFor(ColorMode::Probability, window_->session()).note.contains("3D-MiniNet"));
    QVERIFY(legendFor(ColorMode::Difference, window_->session()).note.contains("Compare with"));
    QVERIFY(legendFor(ColorMode::Range, window_->session()).ramp_high.contains("m"));
  }

  void theAggregatedViewFollowsTheColourMode() {
    auto* view = window_->cloudView();
    window_->session().setScan(8);
    view->setAggregation(5);
    window_->setColorMode(ColorMode::Labels);
    const QImage labels = view->grabFrame();
    window_->setColorMode(ColorMode::Height);
    const QImage height = view->grabFrame();
    window_->setColorMode(ColorMode::Labels);
    view->setAggregation(1);
    QCOMPARE(labels.size(), height.size());
    std::size_t differing = 0, total = 0;
    for (int y = 0; y < labels.height(); y += 3)
      for (int x = 0; x < labels.width(); x += 3, ++total)
        if (labels.pixel(x, y) != height.pixel(x, y)) ++differing;
    QVERIFY2(differing > total / 50, qPrintable(QString("%1 of %2").arg(differing).arg(total)));
  }

  void aStrokeOnAggregatedScansLabelsEveryShownScanAsOneStep() {
    auto& session = window_->session();
    auto* view = window_->cloudView();
    const std::int64_t manual = *session.editSet();
    session.setScan(10);
    view->setAggregation(5);
    window_->setTool(Tool::Rectangle);
    const int steps = session.undoStack()->count();
    const QPoint c = view->rect().center();
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c - QPoint(60, 60));
    QTest::mouseMove(view, c + QPoint(60, 60));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 60));
    window_->setTool(Tool::Navigate);
    QCOMPARE(session.undoStack()->count(), steps + 1);
    const auto history = project().history(manual);
    std::set<std::size_t> scans;
    for (const auto& h : history)
      if (h.group_id == history.back().group_id) scans.insert(h.scan);
    QVERIFY2(scans.size() >= 3, qPrintable(QString::number(scans.size())));
    for (const std::size_t scan : scans) QVERIFY(scan >= 6 && scan <= 10);  // the shown five
    QVERIFY(QString::fromStdString(history.back().description).contains("scans"));
    session.undoStack()->undo();  // one step back, every scan
    for (const auto& h : project().history(manual))
      if (scans.count(h.scan) && h.group_id == history.back().group_id) QVERIFY(h.undone);
    view->setAggregation(1);
  }

  void aLoamRunDoesNotSwitchTheMapOn() {
    QVERIFY(window_->runOdometryComparison(std::nullopt) > 0);
    window_->jobs().waitForAll();
    QVERIFY(!window_->cloudView()->showingOdometryMap());
    auto* show_map = window_->findChild<QAction*>("showOdometryMap");
    QVERIFY(show_map->isEnabled() && !show_map->isChecked());
  }

  void theTrajectoryTopViewHasEqualScales() {
    auto* dock = window_->trajectoryDock();
    dock->show();
    dock->raise();
    dock->refresh();
    QTRY_VERIFY(dock->pathMetresPerPixel().first > 0.0);
    QTest::qWait(100);  // the plot area settles after the first layout
    const auto [x, y] = dock->pathMetresPerPixel();
    QVERIFY2(std::abs(x - y) < 0.02 * std::max(x, y), qPrintable(QString("%1 %2").arg(x).arg(y)));
  }

  void aTrackEditChangesEveryScanOfTheTrackAsOneUndoStep() {
    auto& session = window_->session();
    auto* tracks = window_->trackDock();
    const std::int64_t manual = *session.editSet();
    // The scan whose biggest track spans the most scans.
    int best_row = -1;
    std::size_t best_scan = 0, best_span = 0;
    for (std::size_t scan = 0; scan < 12; ++scan) {
      session.setScan(scan);
      for (int row = 0; row < tracks->rows(); ++row) {
        const QStringList ends = tracks->cell(row, 5).split(QChar(0x2013));
        const std::size_t span =
            ends.size() == 2 ? ends[1].toULongLong() - ends[0].toULongLong() : 0;
        if (span > best_span) {
          best_span = span;
          best_scan = scan;
          best_row = row;
        }
      }
    }
    QVERIFY2(best_span >= 3, "the crowd's walkers are tracked over several scans");
    session.setScan(best_scan);
    tracks->selectRow(best_row);
    QVERIFY(!session.selection().empty());
    session.setTargetLabel(label::make(label::kStatic));
    QVERIFY(tracks->preview());
    const auto pending = tracks->pending();
    QVERIFY2(pending.size() >= 3, qPrintable(QString::number(pending.size())));
    QVERIFY(tracks->findChild<QLabel*>("trackEditSummary")->text().contains("scans"));
    // Nothing changed before Apply: the preview only shows.
    std::map<std::size_t, Labels> before;
    for (const auto& e : pending) {
      before[e.scan] = *project().loadLabels(manual, e.scan);
      for (const std::uint32_t i : e.indices)
        QVERIFY(before[e.scan][i] != label::make(label::kStatic));
    }
    const int steps = session.undoStack()->index();
    QElapsedTimer timer;
    timer.start();
    tracks->apply();
    const double apply_ms = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    QCOMPARE(session.undoStack()->index(), steps + 1);
    for (const auto& e : pending) {
      const auto now = *project().loadLabels(manual, e.scan);
      for (const std::uint32_t i : e.indices) QCOMPARE(now[i], label::make(label::kStatic));
    }
    const auto history = project().history(manual);
    QCOMPARE(std::count_if(history.begin(), history.end(),
                           [&](const auto& h) { return h.group_id == history.back().group_id; }),
             static_cast<long>(pending.size()));
    timer.restart();
    session.undoStack()->undo();  // one step back restores every scan
    const double undo_ms = static_cast<double>(timer.nsecsElapsed()) / 1e6;
    for (const auto& [scan, labels] : before) QCOMPARE(*project().loadLabels(manual, scan), labels);
    session.undoStack()->redo();
    std::printf("track edit over %zu scans: apply %.0f ms, undo %.0f ms\n", pending.size(),
                apply_ms, undo_ms);
    session.setTargetLabel(label::make(label::kMoving));
  }

  void reopeningReturnsToTheScanAndTheComparison() {
    window_->session().setScan(7);
    window_->session().setCompareSet(auto_set_);
    window_->close();
    window_.reset();
    openWindow();
    QCOMPARE(window_->session().currentScan(), std::size_t{7});
    QVERIFY(window_->session().compareSet() == auto_set_);
    // The track edit is still one step on the rebuilt undo stack.
    auto* stack = window_->session().undoStack();
    QVERIFY2(stack->text(stack->count() - 1).startsWith("track "),
             qPrintable(stack->text(stack->count() - 1)));
    window_->session().setCompareSet(std::nullopt);
  }

  void labellerSettingsReadWithUnits() {
    SettingsDialog dialog;
    auto* table = dialog.findChild<QTableWidget*>("labelerParameters");
    QVERIFY(table);
    bool voxel = false;
    for (int row = 0; row < table->rowCount(); ++row)
      if (table->item(row, 0)->data(Qt::UserRole).toString() == "voxel_size_m") {
        voxel = true;
        QCOMPARE(table->item(row, 0)->text(), QString("Voxel edge"));
        QCOMPARE(table->item(row, 1)->text(), QString("0.3"));
        QCOMPARE(table->item(row, 2)->text(), QString("m"));
        QCOMPARE(table->item(row, 3)->text(), QString("from the paper"));
      }
    QVERIFY(voxel);
    for (int row = 0; row < table->rowCount(); ++row)  // every parameter has a readable name
      QVERIFY2(table->item(row, 0)->text() != table->item(row, 0)->data(Qt::UserRole).toString(),
               qPrintable(table->item(row, 0)->text()));
  }

  void theProjectOverviewListsEverySetAndOpensOne() {
    auto* overview = window_->overviewDock();
    overview->refresh();
    // The automatic set and the manual copy the edits made; ground truths are not rows.
    QCOMPARE(overview->rows(), 2);
    const std::int64_t manual = *window_->session().editSet();
    int manual_row = -1;
    for (int row = 0; row < overview->rows(); ++row)
      if (overview->cell(row, 1).startsWith(QString("%1:").arg(manual))) manual_row = row;
    QVERIFY(manual_row >= 0);
    QCOMPARE(overview->cell(manual_row, 7), QString("1"));  // scan 2 accepted
    const auto stored = project().metrics(manual, truth_set_);
    QCOMPARE(overview->cell(manual_row, 3), QString::number(stored.back().iou, 'f', 3));
    // Recall by distance, from the counts the evaluation stored with the metrics.
    const auto bands = project().pooledByRange(manual, truth_set_);
    QVERIFY(!bands.empty());
    QVERIFY2(overview->cell(manual_row, 6)
                 .startsWith(QString("0.5-5 m %1").arg(bands[0].confusion.recall(), 0, 'f', 2)),
             qPrintable(overview->cell(manual_row, 6)));
    QCOMPARE(overview->cell(manual_row, 6).count(" m "), static_cast<int>(bands.size()));
    window_->session().setShownSet(auto_set_);
    overview->openRow(manual_row);
    QCOMPARE(window_->session().shownSet(), manual);
    const QString first = overview->cell(manual_row, 10).section(',', 0, 0);
    QCOMPARE(window_->session().currentScan(), static_cast<std::size_t>(first.toULongLong()));
  }

  void aFreshProjectSaysWhatToDoAndShowsTheJobRunning() {
    const auto sim = test::runJson({"simulate", "--out", (*dir_ / "fresh").string(), "--scans", "6",
                                    "--seed", "22", "--json"});
    const QString fresh = QString::fromStdString((*dir_ / "fresh.dlproj").string());
    test::runJson({"import", sim["sequence"].get<std::string>(), "--project", fresh.toStdString(),
                   "--labels-as", "ground_truth", "--json"});
    QVERIFY2(window_->openProject(fresh), qPrintable(window_->statusBar()->currentMessage()));
    // Only a ground truth: no pair chosen, not "ground truth against ground truth".
    auto* pred = window_->reviewDock()->findChild<QComboBox*>("predSet");
    QCOMPARE(pred->currentIndex(), -1);
    QCOMPARE(window_->reviewDock()->rows(), 0);
    const auto labels = window_->reviewDock()->findChildren<QLabel*>();
    QVERIFY(std::any_of(labels.begin(), labels.end(),
                        [](QLabel* l) { return l->text().contains("run the labeller"); }));
    // A job shows at once: its tab comes forward and the status bar says it runs.
    QVERIFY(window_->runLabeler() > 0);
    auto* jobs = window_->findChild<QDockWidget*>("jobsDock");
    QVERIFY(jobs);
    QVERIFY(!jobs->visibleRegion().isEmpty());
    QVERIFY(!window_->statusBar()->currentMessage().isEmpty());
    window_->jobs().waitForAll();
    QVERIFY(window_->reviewDock()->predSet() > 0);
  }

  /// No dock tab title is cut, and every tool bar button is on its tool bar (none in the
  /// overflow menu), in a window of a laptop's size.
  static void checkTheLayoutFits(MainWindow& window) {
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTest::qWait(100);  // the tabs are fitted once the layout is known
    for (QTabBar* bar : window.findChildren<QTabBar*>())
      for (int i = 0; i < bar->count(); ++i)
        QVERIFY2(bar->tabRect(i).width() >= bar->fontMetrics().horizontalAdvance(bar->tabText(i)),
                 qPrintable(bar->tabText(i)));
    for (QToolBar* bar : window.findChildren<QToolBar*>())
      for (QAction* a : bar->actions())
        if (!a->isSeparator() && bar->widgetForAction(a))
          QVERIFY2(bar->widgetForAction(a)->isVisible(), qPrintable(a->text()));
  }

  void theLayoutFitsAfterTheUserLeftADockNarrow() {
    {
      MainWindow narrow;
      narrow.resize(1280, 800);
      narrow.show();
      QVERIFY(QTest::qWaitForWindowExposed(&narrow));
      narrow.resizeDocks({narrow.findChild<QDockWidget*>("setsDock"),
                          narrow.findChild<QDockWidget*>("reviewDock")},
                         {60, 60}, Qt::Horizontal);
      QTest::qWait(50);
      narrow.close();  // saves the layout, restored by the next window
    }
    MainWindow english;
    checkTheLayoutFits(english);
  }

  void germanTranslatesQtsButtonsAndClassNamesAndFits() {
    QCOMPARE(installTranslation(*qApp, "de"), QString("de"));
    QVERIFY2(qtTranslationInstalled(), "qtbase_de.qm missing: install qt6-translations-l10n");
    {
      QDialogButtonBox box(QDialogButtonBox::Close);
      QCOMPARE(box.button(QDialogButtonBox::Close)->text(), QString("Schließen"));
      QCOMPARE(className(label::kMoving), QString("bewegt"));
      QCOMPARE(className(30), QString("Person"));
      MainWindow german;
      checkTheLayoutFits(german);
    }
    QCOMPARE(installTranslation(*qApp, "en"), QString("en"));
  }

  void cleanupTestCase() {
    if (window_) {
      window_->jobs().waitForAll();
      window_->close();
    }
    window_.reset();
  }
};

QTEST_MAIN(AnnotatorLoopTest)
#include "test_annotator_loop.moc"
