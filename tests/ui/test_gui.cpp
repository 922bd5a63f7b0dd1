// The GUI as a user drives it (Qt Test, a real X server via Xvfb, VTK rendering with Mesa):
// the demo with its background labeler, painting in both views, undo/redo, reopening the
// project, review actions, the aggregated view's level of detail, switching language, and
// screenshots checked for content.
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QPushButton>
#include <QScreen>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>
#include <nlohmann/json.hpp>

#include "core/learning/starter_model.hpp"
#include "core/learning/trainer.hpp"
#include "core/scan/label_table.hpp"
#include "core/scan/sequence.hpp"
#include "tests/ui/gui_test_support.hpp"
#include "ui/app_settings.hpp"
#include "ui/dialogs/train_dialog.hpp"
#include "ui/jobs/job_runner.hpp"
#include "ui/main_window.hpp"
#include "ui/panels/review_dock.hpp"
#include "ui/panels/trajectory_dock.hpp"
#include "ui/session/project_session.hpp"
#include "ui/session/scan_cache.hpp"
#include "ui/translations.hpp"
#include "ui/views/point_cloud_view.hpp"

using namespace dynalabel;
using namespace dynalabel::ui;

class GuiTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  QString project_;

  QString artifact(const QString& name) const {
    const QString base = qEnvironmentVariable("DYNALABEL_TEST_ARTIFACTS",
                                              QDir::current().filePath("test-artifacts"));
    QDir().mkpath(base);
    return QDir(base).filePath(name);
  }

  std::size_t staticPoint() { return test::staticPoint(window_->session(), 10.0f); }

  static double colourfulness(const QImage& image, QRect area, QColor target, int tolerance) {
    std::size_t hits = 0, total = 0;
    area = area.intersected(image.rect());
    for (int y = area.top(); y <= area.bottom(); y += 2)
      for (int x = area.left(); x <= area.right(); x += 2) {
        const QColor c = image.pixelColor(x, y);
        ++total;
        if (std::abs(c.red() - target.red()) + std::abs(c.green() - target.green()) +
                std::abs(c.blue() - target.blue()) <
            tolerance)
          ++hits;
      }
    return total ? static_cast<double>(hits) / static_cast<double>(total) : 0.0;
  }

  std::int64_t setOfKind(store::LabelSetKind kind) {
    for (const auto& s : window_->session().project().labelSets(window_->session().sequenceId()))
      if (s.kind == kind) return s.id;
    return 0;
  }

 private slots:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    qApp->setProperty("dynalabel.testing", true);
    AppSettings::setDemoShown(true);
    window_ = std::make_unique<MainWindow>();
    window_->resize(1500, 950);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    // Help -> Open demo: simulate, import, label in the background, then the IoU review.
    window_->startDemo(dir_.filePath("demo"));
    QTRY_VERIFY_WITH_TIMEOUT(window_->reviewDock()->rows() == 40, 240000);
    window_->jobs().waitForAll();
    project_ = window_->session().projectPath();
  }

  void demoLabelledEveryScanInTheBackground() {
    auto& p = window_->session().project();
    const auto sets = p.labelSets(window_->session().sequenceId());
    QCOMPARE(static_cast<int>(sets.size()), 2);
    QVERIFY(sets[1].kind == store::LabelSetKind::Auto);
    for (std::size_t i = 0; i < 40; ++i) QVERIFY(p.loadLabels(sets[1].id, i).has_value());
    QCOMPARE(window_->session().shownSet(), sets[1].id);
    QVERIFY(p.jobs().back().state == "done");
    QCOMPARE(static_cast<int>(p.metrics(sets[1].id, sets[0].id).size()), 41);
  }

  void paintingInTheRangeImageIsJournalled() {
    window_->session().setScan(5);
    window_->setTool(Tool::Brush);
    const std::size_t point = staticPoint();
    const auto data = window_->session().scanData();
    const QPoint at = window_->rangeView()
                          ->widgetPosition(data->scan.ring[point], data->scan.column[point])
                          .toPoint();
    QTest::mousePress(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseMove(window_->rangeView(), at + QPoint(3, 0));
    QTest::mouseRelease(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at + QPoint(3, 0));
    QVERIFY(label::isMoving(window_->session().labels()[point]));
    QVERIFY(window_->session().editSet().has_value());
    const auto manual = *window_->session().editSet();
    QVERIFY(window_->session().project().labelSet(manual).kind == store::LabelSetKind::Manual);
    QCOMPARE(static_cast<int>(window_->session().project().history(manual).size()), 1);
    QCOMPARE(window_->session().undoStack()->count(), 1);
  }

  void paintingInThe3dViewIsJournalled() {
    window_->session().setScan(6);
    window_->setTool(Tool::Brush);
    auto* view = window_->cloudView();
    std::size_t point = 0;
    QPoint at;
    // A static point whose screen position is inside the view.
    const auto data = window_->session().scanData();
    for (std::size_t i = 0; i < data->scan.size(); i += 37) {
      if (label::classOf(window_->session().labels()[i]) != label::kStatic ||
          data->scan.range(i) < 3.0f)
        continue;
      const QPointF p = view->widgetPosition(i);
      if (std::isnan(p.x()) || !view->rect().adjusted(20, 20, -20, -20).contains(p.toPoint()))
        continue;
      point = i;
      at = p.toPoint();
      break;
    }
    QVERIFY(point > 0);
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseMove(view, at + QPoint(2, 2));
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, at + QPoint(2, 2));
    QVERIFY(label::isMoving(window_->session().labels()[point]));
    QCOMPARE(window_->session().undoStack()->count(), 2);
    std::printf("brush update: range image %.2f ms, 3D colours %.2f ms\n",
                window_->rangeView()->lastUpdateMs(), view->lastUpdateMs());
  }

  void undoAndRedoGoThroughTheJournal() {
    auto* stack = window_->session().undoStack();
    const auto manual = *window_->session().editSet();
    const Labels painted = window_->session().labels();
    stack->undo();
    QVERIFY(window_->session().labels() != painted);
    QVERIFY(window_->session().project().history(manual).back().undone);
    stack->redo();
    QCOMPARE(window_->session().labels(), painted);
    QVERIFY(!window_->session().project().history(manual).back().undone);
  }

  void clusterPickSelectsAWholeObject() {
    window_->session().setScan(8);
    const auto data = window_->session().scanData();
    const auto& labels = window_->session().labels();
    std::size_t moving = 0;
    for (std::size_t i = 0; i < labels.size(); ++i)
      if (label::isMoving(labels[i]) &&
          data->image.index(data->scan.ring[i], data->scan.column[i]) ==
              static_cast<std::int32_t>(i) &&
          data->scan.range(i) < 12.0f &&
          data->world[i].z() > data->sensor.z() - 0.8f) {  // on a body, above the feet
        moving = i;
        break;
      }
    QVERIFY(moving > 0);
    window_->setTool(Tool::ClusterPick);
    const QPoint at = window_->rangeView()
                          ->widgetPosition(data->scan.ring[moving], data->scan.column[moving])
                          .toPoint();
    QTest::mouseClick(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at);
    const auto manual = *window_->session().editSet();
    auto last_edit_points = [&] {
      return window_->session().project().history(manual).back().points;
    };
    const std::size_t picked = last_edit_points();
    QVERIFY(picked > 30);
    window_->session().undoStack()->undo();
    // The pick segments with the labeler's settings: at 85 degrees even a body facing the
    // sensor falls apart.
    const occupancy::LabelerConfig saved = AppSettings::labelerConfig();
    occupancy::LabelerConfig strict = saved;
    strict.segmentation_angle_deg = 85.0;
    AppSettings::setLabelerConfig(strict);
    QTest::mouseClick(window_->rangeView(), Qt::LeftButton, Qt::NoModifier, at);
    AppSettings::setLabelerConfig(saved);
    QVERIFY(last_edit_points() > 0);
    QVERIFY(last_edit_points() < picked);
    window_->session().undoStack()->undo();  // keep the scan as the labeler made it
    window_->setTool(Tool::Navigate);
  }

  void reviewActionsAreStored() {
    window_->session().setScan(3);
    auto* accept = window_->reviewDock()->findChild<QPushButton*>("accept");
    QVERIFY(accept);
    QTest::mouseClick(accept, Qt::LeftButton);
    QVERIFY(window_->session().project().review(window_->session().sequenceId(), 3).status ==
            store::ReviewStatus::Accepted);
  }

  void aggregatedViewUsesALevelOfDetailWhileMoving() {
    auto* view = window_->cloudView();
    window_->session().setScan(25);
    view->setAggregation(20);
    const std::size_t full = view->shownPoints();
    QVERIFY(full > 500000);
    QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, view->rect().center());
    QTest::mouseMove(view, view->rect().center() + QPoint(30, 10));
    QVERIFY(view->showingLevelOfDetail());
    QVERIFY(view->shownPoints() <= 300000);
    QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier,
                        view->rect().center() + QPoint(30, 10));
    QTRY_VERIFY(!view->showingLevelOfDetail());
    QCOMPARE(view->shownPoints(), full);
    const QImage frame = view->grabFrame();
    frame.save(artifact("aggregated.png"));
    QVERIFY(colourfulness(frame, frame.rect(), QColor(235, 40, 40), 60) >
            0.0005);  // moving points in red
    view->setAggregation(1);
  }

  void screenshotsShowTheScanAndItsLabels() {
    window_->session().setScan(10);
    // The review shows the automatic labels against the ground truth, as a user would pick.
    auto* pred = window_->reviewDock()->findChild<QComboBox*>("predSet");
    QVERIFY(pred);
    pred->setCurrentIndex(
        pred->findData(static_cast<qlonglong>(setOfKind(store::LabelSetKind::Auto))));
    QTRY_COMPARE(window_->reviewDock()->rows(), 40);
    window_->reviewDock()->raise();
    QTest::qWait(200);
    const QImage screen = window_->screen()->grabWindow(0).toImage();
    screen.save(artifact("main-window.png"));
    const QImage cloud = window_->cloudView()->grabFrame();
    cloud.save(artifact("cloud-view.png"));
    // Not blank: many different grey levels of points over the background.
    QVERIFY(colourfulness(cloud, cloud.rect(), QColor(15, 18, 25), 30) < 0.97);
    // Label colours where they belong: red pixels in the range image and in the 3D view.
    const QRect range_area(window_->rangeView()->mapTo(window_.get(), QPoint(0, 0)),
                           window_->rangeView()->size());
    const QColor moving = toQColor(labelColor(label::make(label::kMoving)));
    QVERIFY(colourfulness(window_->rangeView()->grab().toImage(), window_->rangeView()->rect(),
                          moving, 90) > 0.001);
    QVERIFY(colourfulness(cloud, cloud.rect(), moving, 90) > 0.0005);
    (void)range_area;
  }

  void loamComparisonShowsTrajectoriesMetricsAndTheMap() {
    const std::int64_t auto_set = setOfKind(store::LabelSetKind::Auto);
    QVERIFY(auto_set > 0);
    auto* dock = window_->trajectoryDock();
    QCOMPARE(dock->deskewPasses(), 1);
    dock->setDeskewPasses(2);
    QVERIFY(window_->runOdometryComparison(auto_set) > 0);
    window_->jobs().waitForAll();
    QCOMPARE(dock->rows(), 2);                 // LOAM and dynamic-aware LOAM
    QCOMPARE(dock->plottedTrajectories(), 3);  // and the ground truth
    for (int row = 0; row < 2; ++row) {
      bool ok = false;
      const double rte = dock->cell(row, 2).toDouble(&ok);
      QVERIFY2(ok && rte > 0.0 && rte < 50.0, qPrintable(dock->cell(row, 2)));
    }
    // The map of the dynamic-aware run, with the features on moving people left out (red):
    // offered in the View menu, shown when the user asks for it, not before.
    QVERIFY(!window_->cloudView()->showingOdometryMap());
    auto* show_map = window_->findChild<QAction*>("showOdometryMap");
    QVERIFY(show_map && show_map->isEnabled() && !show_map->isChecked());
    show_map->trigger();
    QVERIFY(window_->cloudView()->showingOdometryMap());
    QVERIFY(window_->cloudView()->odometryMapPoints() > 1000);
    QVERIFY(window_->cloudView()->odometryDiscardedPoints() > 0);
    const auto stored = window_->session().project().trajectories(window_->session().sequenceId());
    QCOMPARE(static_cast<int>(stored.size()), 2);
    QCOMPARE(QString::fromStdString(stored[1].kind), QString("loam-dynamic-aware"));
    QVERIFY(stored[1].label_set_id == auto_set);
    for (const auto& t : stored)  // the passes chosen in the dock are what ran
      QVERIFY(QString::fromStdString(t.params).contains("\"deskew_passes\":2"));
    dock->grab().save(artifact("trajectories.png"));
    show_map->trigger();
    QVERIFY(!window_->cloudView()->showingOdometryMap());
  }

  void trainingAndInferenceRunAsJobs() {
    const std::int64_t auto_set = setOfKind(store::LabelSetKind::Auto);
    const std::int64_t truth = setOfKind(store::LabelSetKind::GroundTruth);
    // A one-epoch tiny training on three scans as a job, validated on `val`; true when the
    // model file appeared.
    auto trainTinyOn = [&](std::vector<std::int64_t> val, learning::TrainConfig config,
                           const QString& file) {
      config.variant = learning::Variant::Tiny;
      config.epochs = 1;
      config.max_train_scans = 3;
      if (window_->trainModel({auto_set}, val, config, file) <= 0) return false;
      window_->jobs().waitForAll();
      return QFileInfo::exists(file);
    };
    auto trainTiny = [&](learning::TrainConfig config, const QString& file) {
      return trainTinyOn({truth}, config, file);
    };
    // Validated on two sets, the job's result names each set's score beside the pooled one.
    QSignalSpy finished(&window_->jobs(), &JobRunner::finished);
    const QString model = dir_.filePath("models/tiny.pt");
    QVERIFY(trainTinyOn({truth, auto_set}, {}, model));
    QVERIFY(!finished.isEmpty());
    const QString said = finished.last().at(3).toString();
    QVERIFY2(said.contains("validation IoU") && said.contains(QString("set %1 (").arg(truth)) &&
                 said.contains(QString("set %1 (").arg(auto_set)),
             qPrintable(said));
    // Fine-tuning from the dialog: the model chosen to start from reaches the training.
    TrainDialog dialog(window_->session());
    dialog.findChild<QLineEdit*>("initFrom")->setText(model);
    const learning::TrainConfig tune = dialog.config();
    QCOMPARE(QString::fromStdString(tune.init_from), model);
    QVERIFY(tune.residual_offsets.empty());  // a scan alone unless asked
    QVERIFY(!tune.intensity);                // as the starting model was fed it
    QVERIFY(trainTiny(tune, dir_.filePath("models/tiny-tuned.pt")));
    // Training on simulated scans without intensity: the choice reaches the job's record.
    TrainDialog simulated(window_->session());
    auto* intensity = simulated.findChild<QComboBox*>("intensity");
    intensity->setCurrentIndex(intensity->findData(QString("none")));
    QVERIFY(simulated.config().intensity == learning::IntensityEncoding::None);
    QVERIFY(!simulated.config().height_jitter_reprojects);  // the z shift unless asked
    simulated.findChild<QCheckBox*>("heightReprojection")->setChecked(true);
    QVERIFY(simulated.config().height_jitter_reprojects);
    QVERIFY(!simulated.config().keep_best_epoch);  // the last epoch's weights unless asked
    simulated.findChild<QCheckBox*>("keepBestEpoch")->setChecked(true);
    QVERIFY(simulated.config().keep_best_epoch);
    QVERIFY(trainTiny(simulated.config(), dir_.filePath("models/tiny-no-intensity.pt")));
    std::string last_training;  // jobs come in the order they started
    for (const auto& job : window_->session().project().jobs())
      if (job.kind == "train") last_training = job.params;
    const auto recorded = nlohmann::json::parse(last_training);
    QCOMPARE(recorded.value("intensity", ""), std::string("none"));
    QCOMPARE(recorded.value("height_jitter_reprojects", false), true);
    QCOMPARE(recorded.value("keep_best_epoch", false), true);
    const std::int64_t shown_before = window_->session().shownSet();
    QVERIFY(window_->runInference(model) > 0);
    window_->jobs().waitForAll();
    const std::int64_t model_set = setOfKind(store::LabelSetKind::Model);
    QVERIFY(model_set > 0);
    QCOMPARE(window_->session().shownSet(), model_set);
    QVERIFY(window_->session().compareSet() == shown_before);  // model vs the labels before
    QVERIFY(window_->session().project().loadFlags(model_set, 0).has_value());  // probabilities
    // The views get the model's probabilities, not labeler diagnostics.
    QCOMPARE(window_->session().probabilities().size(), window_->session().scanData()->scan.size());
    QVERIFY(window_->session().flags().empty());
    window_->setColorMode(ColorMode::Probability);
    QVERIFY(!window_->rangeView()->grab().toImage().isNull());
    window_->setColorMode(ColorMode::Labels);
    // Without a ground truth comparison the review lists every scan by how unsure the model is.
    auto* pred = window_->reviewDock()->findChild<QComboBox*>("predSet");
    auto* truth_box = window_->reviewDock()->findChild<QComboBox*>("truthSet");
    pred->setCurrentIndex(pred->findData(static_cast<qlonglong>(model_set)));
    truth_box->setCurrentIndex(truth_box->findData(static_cast<qlonglong>(model_set)));
    auto* table = window_->reviewDock()->findChild<QTableWidget*>("iouTable");
    QTRY_COMPARE(table->rowCount(), 40);
    for (int row = 0; row < 40; ++row) QVERIFY(table->item(row, 5) != nullptr);
    QVERIFY(table->item(0, 5)->data(Qt::UserRole).toDouble() >=
            table->item(39, 5)->data(Qt::UserRole).toDouble());
    window_->session().setShownSet(shown_before);
    window_->session().setCompareSet(std::nullopt);
    // Comparing scans: the dialog's choice reaches the training, and the model's inference
    // computes the same residuals.
    TrainDialog comparing(window_->session());
    comparing.findChild<QCheckBox*>("compareScans")->setChecked(true);
    const learning::TrainConfig residual = comparing.config();
    QCOMPARE(residual.residual_offsets, learning::kComparedScanOffsets);
    const QString residual_model = dir_.filePath("models/tiny-residual.pt");
    QVERIFY(trainTiny(residual, residual_model));
    QVERIFY(window_->runInference(residual_model) > 0);
    window_->jobs().waitForAll();
    const std::int64_t residual_set = window_->session().shownSet();
    QVERIFY(residual_set != model_set && residual_set != shown_before);
    QVERIFY(window_->session().project().loadLabels(residual_set, 39).has_value());
    window_->session().setShownSet(shown_before);
    window_->session().setCompareSet(std::nullopt);
    // Fine-tuning the starter model from the dialog: 'starter' becomes the shipped file whose
    // input the training asks for, as with train --init-from starter.
    TrainDialog from_starter(window_->session());
    from_starter.findChild<QCheckBox*>("compareScans")->setChecked(true);
    QTest::mouseClick(from_starter.findChild<QPushButton*>("useStarter"), Qt::LeftButton);
    const learning::TrainConfig starter_tune = from_starter.config();
    QCOMPARE(starter_tune.init_from, std::string(learning::kStarterModelName));
    QVERIFY(starter_tune.variant == learning::Variant::Tiny);
    QVERIFY(trainTiny(starter_tune, dir_.filePath("models/tiny-from-starter.pt")));
    std::string starter_training;
    for (const auto& job : window_->session().project().jobs())
      if (job.kind == "train") starter_training = job.params;
    QVERIFY(QString::fromStdString(nlohmann::json::parse(starter_training).value("init_from", ""))
                .endsWith("starter-tiny-compare.pt"));
    // Running the starter model from the Jobs menu: the sequence has poses, so the one that
    // compares scans runs, into a model set of its own.
    QAction* run_starter = nullptr;
    for (QAction* a : window_->allActions())
      if (a->objectName() == "runStarterModel") run_starter = a;
    QVERIFY(run_starter);
    run_starter->trigger();
    window_->jobs().waitForAll();
    const std::int64_t starter_set = window_->session().shownSet();
    QVERIFY(starter_set != shown_before && starter_set != residual_set);
    QVERIFY(window_->session().project().loadLabels(starter_set, 39).has_value());
    std::string starter_inference;  // the set's provenance names the model it came from
    for (const auto& set : window_->session().project().labelSets(window_->session().sequenceId()))
      if (set.id == starter_set) starter_inference = set.params;
    QVERIFY(QString::fromStdString(nlohmann::json::parse(starter_inference).value("model", ""))
                .endsWith("starter-tiny-compare.pt"));
    QVERIFY(!nlohmann::json::parse(starter_inference).value("flip_average", true));
    // ... along the poses refined by ICP, as the CLI's infer takes them.
    QVERIFY(nlohmann::json::parse(starter_inference).value("poses_refined", false));
    // ... and fused over time in both directions, as the CLI's infer by default.
    QVERIFY(nlohmann::json::parse(starter_inference).value("temporal_fusion", false));
    QVERIFY(nlohmann::json::parse(starter_inference).value("fused_both_directions", false));
    // With "Average models with each scan's mirror image" checked, it runs so.
    auto* flip_average = window_->findChild<QAction*>("flipAverage");
    QVERIFY(flip_average && flip_average->isCheckable() && !flip_average->isChecked());
    // Unchecking "Fuse model labels over time" labels each scan on its own.
    auto* temporal_fusion = window_->findChild<QAction*>("temporalFusion");
    QVERIFY(temporal_fusion && temporal_fusion->isCheckable() && temporal_fusion->isChecked());
    flip_average->setChecked(true);
    temporal_fusion->setChecked(false);
    run_starter->trigger();
    window_->jobs().waitForAll();
    flip_average->setChecked(false);
    temporal_fusion->setChecked(true);
    const std::int64_t flipped_set = window_->session().shownSet();
    QVERIFY(flipped_set != starter_set);
    std::string flipped_inference;
    for (const auto& set : window_->session().project().labelSets(window_->session().sequenceId()))
      if (set.id == flipped_set) flipped_inference = set.params;
    QVERIFY(nlohmann::json::parse(flipped_inference).value("flip_average", false));
    QVERIFY(!nlohmann::json::parse(flipped_inference).value("temporal_fusion", true));
    window_->session().setShownSet(shown_before);
    window_->session().setCompareSet(std::nullopt);
  }

  void theWindowKeepsRespondingWhileATrainingRuns() {
    // The training runs on a job's thread: the event loop turns on between its epochs, and a
    // timer every 10 ms is never held up long enough for the window to look hung.
    learning::TrainConfig config;
    config.variant = learning::Variant::Tiny;
    config.epochs = 3;
    config.max_train_scans = 12;
    QElapsedTimer clock;
    qint64 last_tick = 0, longest_gap = 0;
    int ticks = 0, epochs_reported = 0, ticks_at_first_epoch = -1;
    QTimer timer;
    timer.setInterval(10);
    connect(&timer, &QTimer::timeout, [&] {
      longest_gap = std::max(longest_gap, clock.elapsed() - last_tick);
      last_tick = clock.elapsed();
      ++ticks;
    });
    const auto epoch_reports =
        connect(&window_->jobs(), &JobRunner::progress,
                [&](int, const QString& stage, qint64, qint64, const QString&) {
                  if (stage != learning::kEpochStage) return;
                  if (++epochs_reported == 1) ticks_at_first_epoch = ticks;
                });
    clock.start();
    timer.start();
    QVERIFY(window_->trainModel({setOfKind(store::LabelSetKind::Auto)}, {}, config,
                                dir_.filePath("models/tiny-responsive.pt")) > 0);
    while (window_->jobs().running() > 0) QTest::qWait(5);
    timer.stop();
    disconnect(epoch_reports);
    qInfo() << "training" << clock.elapsed() << "ms:" << ticks << "ticks of 10 ms, longest gap"
            << longest_gap << "ms," << epochs_reported << "epochs reported";
    QCOMPARE(epochs_reported, 3);
    QVERIFY2(ticks > ticks_at_first_epoch && ticks_at_first_epoch > 0,
             "the event loop turned before and after the first epoch");
    QVERIFY2(ticks >= clock.elapsed() / 100, "at least one tick in ten came through");
    QVERIFY2(longest_gap < 2000, "no gap a user would take for a hang");
  }

  void reopeningTheProjectFindsTheEdits() {
    const auto manual = *window_->session().editSet();
    window_->close();
    window_.reset();
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QVERIFY(window_->openProject(project_));
    QCOMPARE(window_->session().shownSet(), manual);
    // Two brush strokes applied, the cluster pick undone (still redoable).
    QCOMPARE(window_->session().undoStack()->count(), 3);
    QCOMPARE(window_->session().undoStack()->index(), 2);
    // Undo after the restart still works, through the journal.
    window_->session().undoStack()->undo();
    QVERIFY(window_->session().project().history(manual).back().undone);
    window_->session().undoStack()->redo();
  }

  void switchingLanguageTranslatesTheInterface() {
    QCOMPARE(installTranslation(*qApp, "de"), QString("de"));
    {
      MainWindow german;
      QStringList menus;
      for (QAction* a : german.menuBar()->actions()) menus << a->text();
      QVERIFY2(menus.contains("&Datei"), qPrintable(menus.join(", ")));
      QVERIFY(menus.contains("&Hilfe"));
    }
    QCOMPARE(installTranslation(*qApp, "en"), QString("en"));
    MainWindow english;
    QCOMPARE(english.menuBar()->actions().first()->text(), QString("&File"));
  }

  void aScanThePosesDoNotCoverIsShownAndSaidSo() {
    // Three scans 0.1 s apart; the middle one claims points 2 s into its sweep, far past the
    // poses (even extended by a sweep): it cannot be deskewed.
    std::vector<Scan> scans(3);
    for (std::size_t k = 0; k < scans.size(); ++k) {
      Scan& s = scans[k];
      s.stamp_ns = static_cast<std::int64_t>(k) * 100'000'000;
      s.pose = Pose::Identity();
      s.pose.translation().x() = 0.1 * static_cast<double>(k);
      s.resize(2);
      s.xyz = {{5.0f, 0.0f, 0.0f}, {0.0f, 5.0f, 0.0f}};
      s.time = {0.0f, k == 1 ? 2.0f : 0.05f};
      s.ring = {10, 10};
      s.column = {0, 512};
    }
    auto sequence = std::make_shared<InMemorySequence>(SensorModel::os1_64(), scans);
    ScanCache cache(sequence);
    QVERIFY(cache.get(0)->deskew_problem.empty());
    const auto shown = cache.get(1);
    QCOMPARE(shown->scan.size(), std::size_t{2});  // shown, as recorded
    QVERIFY2(QString::fromStdString(shown->deskew_problem).contains("scan 1"),
             shown->deskew_problem.c_str());
  }

  void scansAreNumberedAsInTheirFileNames() {
    window_->session().setScan(2);
    const auto* number = window_->findChild<QLabel*>("scanNumber");
    QVERIFY(number);
    QVERIFY2(number->text().startsWith("scan 2 "), qPrintable(number->text()));
    const auto* table = window_->reviewDock()->findChild<QTableWidget*>("iouTable");
    QVERIFY(table);
    QVERIFY(table->verticalHeader()->isHidden());  // no row numbers beside the scan numbers
  }

  void cleanupTestCase() {
    if (window_) {
      window_->jobs().waitForAll();
      window_->close();
    }
    window_.reset();
  }
};

QTEST_MAIN(GuiTest)
#include "test_gui.moc"
