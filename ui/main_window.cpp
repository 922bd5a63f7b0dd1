#include "ui/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QSettings>
#include <QSpinBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include "core/scan/label_table.hpp"
#include "ui/app_settings.hpp"
#include "ui/dialogs/settings_dialog.hpp"
#include "ui/dialogs/shortcuts_dialog.hpp"
#include "ui/jobs/job_runner.hpp"
#include "ui/panels/history_dock.hpp"
#include "ui/panels/jobs_dock.hpp"
#include "ui/panels/overview_dock.hpp"
#include "ui/panels/review_dock.hpp"
#include "ui/panels/sets_dock.hpp"
#include "ui/panels/timeline_widget.hpp"
#include "ui/panels/track_dock.hpp"
#include "ui/panels/trajectory_dock.hpp"
#include "ui/session/project_session.hpp"
#include "ui/views/color_legend.hpp"
#include "ui/views/point_cloud_view.hpp"

namespace dynalabel::ui {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setObjectName("mainWindow");
  session_ = new ProjectSession(this);
  runner_ = new JobRunner(this);
  auto* splitter = new QSplitter(Qt::Vertical, this);
  range_view_ = new RangeImageView(*session_, splitter);
  range_view_->setObjectName("rangeView");
  cloud_view_ = new PointCloudView(*session_, splitter);
  cloud_view_->setObjectName("cloudView");
  cloud_view_->setPointSize(AppSettings::pointSize());
  // The legend sits between the two views: it explains the colours of both.
  auto* range_pane = new QWidget(splitter);
  auto* range_layout = new QVBoxLayout(range_pane);
  range_layout->setContentsMargins(0, 0, 0, 0);
  range_layout->setSpacing(0);
  range_view_->setParent(range_pane);
  range_layout->addWidget(range_view_, 1);
  legend_ = new ColorLegend(*session_, range_pane);
  range_layout->addWidget(legend_);
  splitter->addWidget(range_pane);
  splitter->addWidget(cloud_view_);
  splitter->setStretchFactor(0, 1);
  splitter->setStretchFactor(1, 3);
  setCentralWidget(splitter);
  hover_ = new QLabel(this);
  statusBar()->addPermanentWidget(hover_, 1);
  setAcceptDrops(true);

  buildActions();
  buildToolBars();
  buildDocks();
  buildMenus();

  connect(range_view_, &RangeImageView::hovered, hover_, &QLabel::setText);
  connect(session_, &ProjectSession::errorOccurred, this, &MainWindow::showError);
  connect(session_, &ProjectSession::scanWarning, this,
          [this](const QString& message) { statusBar()->showMessage(message, 10000); });
  connect(session_, &ProjectSession::projectChanged, this, &MainWindow::updateTitle);
  connect(session_, &ProjectSession::sequenceChanged, this, &MainWindow::updateTitle);
  // A running job shows in the status bar and its tab comes forward: the user sees work going on.
  connect(runner_, &JobRunner::started, this, [this](int, const QString& name) {
    statusBar()->showMessage(tr("%1: starting").arg(name));
    jobs_dock_->show();
    jobs_dock_->raise();
  });
  connect(runner_, &JobRunner::progress, this,
          [this](int, const QString& stage, qint64 done, qint64 total, const QString&) {
            if (total > 0)
              statusBar()->showMessage(tr("%1: %2 of %3").arg(stage).arg(done).arg(total));
          });
  connect(runner_, &JobRunner::finished, this,
          [this](int, bool ok, bool cancelled, const QString& message) {
            if (!ok && !cancelled)
              showError(message);
            else
              statusBar()->showMessage(message, 8000);
          });
  resize(1500, 950);
  QSettings settings;
  restoreGeometry(settings.value("window/geometry").toByteArray());
  // A layout saved by a version with other docks or tool bars is not restored (Qt refuses a
  // state of another version): the new docks and the tool bar rows would be lost in it.
  restoreState(settings.value("window/state").toByteArray(), kLayoutVersion);
  updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildActions() {
  auto make = [this](const QString& text, const QKeySequence& key, auto slot) {
    auto* a = new QAction(text, this);
    a->setShortcut(key);
    connect(a, &QAction::triggered, this, slot);
    actions_ << a;
    addAction(a);
    return a;
  };
  make(tr("&New project..."), QKeySequence::New, [this] {
    newProject();
  })->setObjectName("newProject");
  make(tr("&Open project..."), QKeySequence::Open, [this] { openProjectDialog(); });
  make(tr("&Add sequence..."), QKeySequence(Qt::CTRL | Qt::Key_I), [this] { addSequenceDialog(); });
  make(tr("&Export dataset..."), QKeySequence(Qt::CTRL | Qt::Key_E), [this] { exportDialog(); });
  make(tr("&Quit"), QKeySequence::Quit, [this] { close(); });
  QAction* undo = session_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = session_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  actions_ << undo << redo;
  addAction(undo);
  addAction(redo);
  make(tr("&Settings..."), QKeySequence(Qt::CTRL | Qt::Key_Comma), [this] {
    SettingsDialog d(this);
    if (d.exec() == QDialog::Accepted) {
      session_->setProperty("author", AppSettings::author());
      cloud_view_->setPointSize(AppSettings::pointSize());
    }
  });
  make(tr("Run &labeler"), QKeySequence(Qt::CTRL | Qt::Key_L), [this] { runLabeler(); });
  make(tr("Next scan"), QKeySequence(Qt::Key_Right), [this] { timeline_->step(1); });
  make(tr("Previous scan"), QKeySequence(Qt::Key_Left), [this] { timeline_->step(-1); });
  make(tr("Ten scans forward"), QKeySequence(Qt::Key_PageDown), [this] { timeline_->step(10); });
  make(tr("Ten scans back"), QKeySequence(Qt::Key_PageUp), [this] { timeline_->step(-10); });
  make(tr("First scan"), QKeySequence(Qt::Key_Home), [this] { timeline_->step(-1000000); });
  make(tr("Last scan"), QKeySequence(Qt::Key_End), [this] { timeline_->step(1000000); });
  make(tr("Play / pause"), QKeySequence(Qt::Key_Space), [this] { timeline_->togglePlay(); });
  make(tr("Erase to static"), QKeySequence(Qt::Key_E), [this] {
    target_class_->setCurrentIndex(target_class_->findData(static_cast<int>(label::kStatic)));
  });
  make(tr("Label as moving"), QKeySequence(Qt::Key_M), [this] {
    target_class_->setCurrentIndex(target_class_->findData(static_cast<int>(label::kMoving)));
  });
  make(tr("Clear selection"), QKeySequence(Qt::Key_Escape), [this] {
    session_->setSelection({});
  })->setObjectName("clearSelection");
  make(tr("Open &demo"), QKeySequence(), [this] { startDemo(); });
  make(tr("&Keyboard shortcuts"), QKeySequence::HelpContents,
       [this] { ShortcutsDialog(actions_, this).exec(); });
  make(tr("&About dynalabel"), QKeySequence(), [this] {
    QMessageBox::about(this, tr("About dynalabel"),
                       tr("<b>dynalabel</b><br>Automatic labels of moving objects in LiDAR "
                          "sequences, their review and "
                          "correction, curated dataset export.<br>Method: occupancy grid based "
                          "detection with two-stage "
                          "clustering (DOALS)."));
  });

  make(tr("&Train 3D-MiniNet..."), QKeySequence(), [this] {
    trainDialog();
  })->setObjectName("trainModel");
  make(tr("Run 3D-&MiniNet..."), QKeySequence(), [this] {
    inferenceDialog();
  })->setObjectName("runModel");
  make(tr("Run the &starter model"), QKeySequence(), [this] {
    runStarterModel();
  })->setObjectName("runStarterModel");
  make(tr("Compare L&OAM trajectories"), QKeySequence(Qt::CTRL | Qt::Key_T), [this] {
    const std::int64_t shown = session_->shownSet();
    runOdometryComparison(shown > 0 ? std::optional<std::int64_t>(shown) : std::nullopt);
  })->setObjectName("compareOdometry");

  tools_ = new QActionGroup(this);
  const std::tuple<QString, Qt::Key, Tool> tools[] = {
      {tr("Navigate"), Qt::Key_N, Tool::Navigate},
      {tr("Brush"), Qt::Key_B, Tool::Brush},
      {tr("Lasso"), Qt::Key_L, Tool::Lasso},
      {tr("Rectangle"), Qt::Key_R, Tool::Rectangle},
      {tr("Cluster pick"), Qt::Key_C, Tool::ClusterPick}};
  for (const auto& [text, key, tool] : tools) {
    auto* a = new QAction(text, tools_);
    a->setCheckable(true);
    a->setShortcut(QKeySequence(key));
    a->setData(static_cast<int>(tool));
    connect(a, &QAction::triggered, this, [this, t = tool] { setTool(t); });
    actions_ << a;
    addAction(a);
  }
  tools_->actions().first()->setChecked(true);
}

void MainWindow::buildToolBars() {
  auto* tools = addToolBar(tr("Tools"));
  tools->setObjectName("toolsToolBar");
  tools->addActions(tools_->actions());
  tools->addSeparator();
  tools->addWidget(new QLabel(tr(" Brush radius ")));
  brush_radius_ = new QSpinBox(this);
  brush_radius_->setRange(1, 60);
  brush_radius_->setValue(4);
  tools->addWidget(brush_radius_);
  tools->addWidget(new QLabel(tr(" Class ")));
  target_class_ = new QComboBox(this);
  target_class_->setObjectName("targetClass");
  for (const auto& c : LabelTable::builtin().classes()) {
    QPixmap swatch(12, 12);
    swatch.fill(QColor(c.rgb[0], c.rgb[1], c.rgb[2]));
    target_class_->addItem(QIcon(swatch), tr("%1 (%2)").arg(className(c.id)).arg(c.id),
                           static_cast<int>(c.id));
  }
  target_class_->setCurrentIndex(target_class_->findData(static_cast<int>(label::kMoving)));
  tools->addWidget(target_class_);
  tools->addWidget(new QLabel(tr(" Instance ")));
  instance_ = new QSpinBox(this);
  instance_->setRange(0, 65535);
  tools->addWidget(instance_);
  auto update_target = [this] {
    session_->setTargetLabel(
        label::make(static_cast<std::uint16_t>(target_class_->currentData().toInt()),
                    static_cast<std::uint16_t>(instance_->value())));
  };
  connect(target_class_, &QComboBox::currentIndexChanged, this, update_target);
  connect(instance_, &QSpinBox::valueChanged, this, update_target);
  connect(brush_radius_, &QSpinBox::valueChanged, this, [this](int r) {
    range_view_->setBrushRadius(r);
    cloud_view_->setBrushRadius(4 * r);
  });
  range_view_->setBrushRadius(brush_radius_->value());
  cloud_view_->setBrushRadius(4 * brush_radius_->value());

  // The view tools get their own row: side by side with the editing tools they overflow in
  // German, and the overflow hides the Trajectory button.
  addToolBarBreak();
  auto* view = addToolBar(tr("View"));
  view->setObjectName("viewToolBar");
  view->addWidget(new QLabel(tr(" Colour ")));
  color_mode_ = new QComboBox(this);
  color_mode_->setObjectName("colorMode");
  color_mode_->addItem(tr("Labels"), static_cast<int>(ColorMode::Labels));
  color_mode_->addItem(tr("Intensity"), static_cast<int>(ColorMode::Intensity));
  color_mode_->addItem(tr("Range"), static_cast<int>(ColorMode::Range));
  color_mode_->addItem(tr("Height"), static_cast<int>(ColorMode::Height));
  color_mode_->addItem(tr("Difference of two sets"), static_cast<int>(ColorMode::Difference));
  color_mode_->addItem(tr("Model probability"), static_cast<int>(ColorMode::Probability));
  connect(color_mode_, &QComboBox::currentIndexChanged, this,
          [this] { setColorMode(static_cast<ColorMode>(color_mode_->currentData().toInt())); });
  view->addWidget(color_mode_);
  view->addWidget(new QLabel(tr(" Scans shown ")));
  aggregation_ = new QSpinBox(this);
  aggregation_->setObjectName("aggregation");
  aggregation_->setRange(1, 100);
  aggregation_->setToolTip(
      tr("Aggregate this many scans in the world frame, in the chosen colours"));
  connect(aggregation_, &QSpinBox::valueChanged, this,
          [this](int n) { cloud_view_->setAggregation(n); });
  view->addWidget(aggregation_);
  view->addWidget(new QLabel(tr(" Camera ")));
  camera_ = new QComboBox(this);
  camera_->addItem(tr("Orbit"), static_cast<int>(CameraPreset::Orbit));
  camera_->addItem(tr("Top"), static_cast<int>(CameraPreset::Top));
  camera_->addItem(tr("Follow sensor"), static_cast<int>(CameraPreset::FollowSensor));
  connect(camera_, &QComboBox::currentIndexChanged, this, [this] {
    cloud_view_->setCameraPreset(static_cast<CameraPreset>(camera_->currentData().toInt()));
  });
  view->addWidget(camera_);
  auto* trajectory = view->addAction(tr("Trajectory"));
  trajectory->setCheckable(true);
  trajectory->setChecked(true);
  connect(trajectory, &QAction::toggled, this,
          [this](bool on) { cloud_view_->setShowTrajectory(on); });
}

void MainWindow::buildDocks() {
  sets_dock_ = new SetsDock(*session_, this);
  addDockWidget(Qt::LeftDockWidgetArea, sets_dock_);
  history_dock_ = new HistoryDock(*session_, this);
  addDockWidget(Qt::LeftDockWidgetArea, history_dock_);
  review_dock_ = new ReviewDock(*session_, this);
  addDockWidget(Qt::RightDockWidgetArea, review_dock_);
  jobs_dock_ = new JobsDock(*runner_, this);
  addDockWidget(Qt::RightDockWidgetArea, jobs_dock_);
  auto* timeline_dock = new QDockWidget(tr("Timeline"), this);
  timeline_dock->setObjectName("timelineDock");
  timeline_ = new TimelineWidget(*session_, timeline_dock);
  timeline_dock->setWidget(timeline_);
  addDockWidget(Qt::BottomDockWidgetArea, timeline_dock);

  auto* filters = new QDockWidget(tr("Filters"), this);
  filters->setObjectName("filtersDock");
  auto* body = new QWidget(filters);
  auto* form = new QFormLayout(body);
  auto* lo = new QDoubleSpinBox(body);
  auto* hi = new QDoubleSpinBox(body);
  for (auto* s : {lo, hi}) {
    s->setRange(-100.0, 100.0);
    s->setSuffix(tr(" m"));
    s->setSingleStep(0.25);
  }
  lo->setValue(-100.0);
  hi->setValue(100.0);
  auto apply = [this, lo, hi] {
    session_->setHeightFilter(static_cast<float>(lo->value()), static_cast<float>(hi->value()));
  };
  connect(lo, &QDoubleSpinBox::valueChanged, this, apply);
  connect(hi, &QDoubleSpinBox::valueChanged, this, apply);
  form->addRow(tr("Height from"), lo);
  form->addRow(tr("to"), hi);
  filters->setWidget(body);
  addDockWidget(Qt::LeftDockWidgetArea, filters);
  track_dock_ = new TrackDock(*session_, this);
  addDockWidget(Qt::LeftDockWidgetArea, track_dock_);
  tabifyDockWidget(sets_dock_, history_dock_);
  tabifyDockWidget(history_dock_, filters);
  tabifyDockWidget(filters, track_dock_);
  trajectory_dock_ = new TrajectoryDock(*session_, this);
  addDockWidget(Qt::RightDockWidgetArea, trajectory_dock_);
  overview_dock_ = new OverviewDock(*session_, this);
  addDockWidget(Qt::RightDockWidgetArea, overview_dock_);
  tabifyDockWidget(review_dock_, jobs_dock_);
  tabifyDockWidget(jobs_dock_, trajectory_dock_);
  tabifyDockWidget(trajectory_dock_, overview_dock_);
  sets_dock_->raise();
  review_dock_->raise();

  connect(trajectory_dock_, &TrajectoryDock::compareRequested, this, [this] {
    const std::int64_t shown = session_->shownSet();
    runOdometryComparison(shown > 0 ? std::optional<std::int64_t>(shown) : std::nullopt);
  });
  connect(sets_dock_, &SetsDock::addSequenceRequested, this, &MainWindow::addSequenceDialog);
  connect(sets_dock_, &SetsDock::runLabelerRequested, this, &MainWindow::runLabeler);
  // Choosing a set to compare with is asking to see the difference.
  connect(sets_dock_, &SetsDock::compareChosen, this, [this](std::int64_t set) {
    if (set > 0) setColorMode(ColorMode::Difference);
  });
  connect(review_dock_, &ReviewDock::evaluateRequested, this,
          [this](std::int64_t p, std::int64_t t) { computeIou(p, t); });
  connect(review_dock_, &ReviewDock::scoresChanged, this,
          [this](const std::vector<double>& s) { timeline_->setScores(s); });
  connect(review_dock_, &ReviewDock::reviewChanged, timeline_, &TimelineWidget::refreshReviews);
  connect(review_dock_, &ReviewDock::reviewChanged, overview_dock_, &OverviewDock::refresh);
}

void MainWindow::buildMenus() {
  auto* file = menuBar()->addMenu(tr("&File"));
  file->addActions({actions_[0], actions_[1]});
  recent_menu_ = file->addMenu(tr("Recent projects"));
  refreshRecentMenu();
  file->addActions({actions_[2], actions_[3]});
  file->addSeparator();
  file->addAction(actions_[4]);
  auto* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addActions({actions_[5], actions_[6]});
  edit->addSeparator();
  edit->addAction(actions_[7]);
  auto* tools = menuBar()->addMenu(tr("&Tools"));
  tools->addActions(tools_->actions());
  tools->addSeparator();
  for (QAction* a : actions_)
    if (a->text() == tr("Erase to static") || a->text() == tr("Label as moving"))
      tools->addAction(a);
  auto* view = menuBar()->addMenu(tr("&View"));
  for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
  hide_menu_ = view->addMenu(tr("Hide classes"));
  for (const auto& c : LabelTable::builtin().classes()) {
    auto* a = hide_menu_->addAction(tr("%1 (%2)").arg(className(c.id)).arg(c.id));
    a->setCheckable(true);
    connect(a, &QAction::toggled, this,
            [this, id = c.id](bool on) { session_->setClassHidden(id, on); });
  }
  show_map_ = view->addAction(tr("LOAM map with dynamic points left out"));
  show_map_->setObjectName("showOdometryMap");
  show_map_->setCheckable(true);
  show_map_->setEnabled(false);
  connect(show_map_, &QAction::toggled, this,
          [this](bool on) { cloud_view_->setShowOdometryMap(on); });
  auto* jobs = menuBar()->addMenu(tr("&Jobs"));
  jobs->setToolTipsVisible(true);
  jobs->addAction(actions_[8]);
  jobs->addSeparator();
  // How the two model runs run (infer --flip-average); off, as in the CLI.
  flip_average_ = new QAction(tr("Average models with each scan's mirror image"), this);
  flip_average_->setObjectName("flipAverage");
  flip_average_->setCheckable(true);
  flip_average_->setToolTip(
      tr("The model also runs on each scan mirrored and the two moving probabilities are "
         "averaged: steadier labels, 1.7 times the time"));
  // On, as in the CLI (infer --no-temporal-fusion turns it off).
  temporal_fusion_ = new QAction(tr("Fuse model labels over time"), this);
  temporal_fusion_->setObjectName("temporalFusion");
  temporal_fusion_->setCheckable(true);
  temporal_fusion_->setChecked(true);
  temporal_fusion_->setToolTip(
      tr("Each point's moving probability is fused with its place's in the scans before and "
         "after, along the sequence's poses: fewer labels that flicker from scan to scan"));
  for (const char* name : {"trainModel", "runModel", "runStarterModel", "flipAverage",
                           "temporalFusion", "compareOdometry"}) {
    if (flip_average_->objectName() == name) jobs->addAction(flip_average_);
    if (temporal_fusion_->objectName() == name) jobs->addAction(temporal_fusion_);
    for (QAction* a : actions_)
      if (a->objectName() == name) jobs->addAction(a);
  }
  auto* help = menuBar()->addMenu(tr("&Help"));
  for (QAction* a : actions_)
    if (a->text() == tr("Open &demo") || a->text() == tr("&Keyboard shortcuts") ||
        a->text() == tr("&About dynalabel"))
      help->addAction(a);
}

QList<QAction*> MainWindow::allActions() const {
  return actions_;
}

void MainWindow::refreshRecentMenu() {
  recent_menu_->clear();
  for (const QString& path : AppSettings::recentProjects())
    recent_menu_->addAction(path, this, [this, path] { openProject(path); });
  recent_menu_->setEnabled(!recent_menu_->isEmpty());
}

void MainWindow::setTool(Tool tool) {
  range_view_->setTool(tool);
  cloud_view_->setTool(tool);
  for (QAction* a : tools_->actions())
    if (a->data().toInt() == static_cast<int>(tool)) a->setChecked(true);
}

void MainWindow::setColorMode(ColorMode mode) {
  range_view_->setColorMode(mode);
  cloud_view_->setColorMode(mode);
  legend_->setColorMode(mode);
  const int index = color_mode_->findData(static_cast<int>(mode));
  if (index != color_mode_->currentIndex()) color_mode_->setCurrentIndex(index);
}

bool MainWindow::openProject(const QString& path, bool create) {
  try {
    session_->openProject(path, create);
    refreshRecentMenu();
    return true;
  } catch (const std::exception& e) {
    showError(QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::newProject() {
  const QString path = QFileDialog::getSaveFileName(this, tr("New project"), QString(),
                                                    tr("dynalabel projects (*.dlproj)"));
  if (path.isEmpty()) return;
  openProject(path.endsWith(".dlproj") ? path : path + ".dlproj", true);
}

void MainWindow::openProjectDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                    tr("dynalabel projects (*.dlproj)"));
  if (!path.isEmpty()) openProject(path);
}

void MainWindow::addSequenceDialog() {
  if (!session_->hasProject()) {
    showError(tr("Open or create a project first."));
    return;
  }
  const QString path =
      QFileDialog::getExistingDirectory(this, tr("Add a sequence folder (SemanticKITTI or PCD)"));
  if (!path.isEmpty()) addSequencePath(path);
}

void MainWindow::addSequencePath(const QString& path) {
  bool ok = false;
  const QString location =
      QInputDialog::getText(this, tr("Location"), tr("Where was it recorded? (for dataset splits)"),
                            QLineEdit::Normal, QString(), &ok);
  try {
    session_->addSequence(path, ok ? location : QString(), true);
  } catch (const std::exception& e) {
    showError(QString::fromUtf8(e.what()));
  }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* e) {
  if (e->mimeData()->hasUrls()) e->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* e) {
  for (const QUrl& url : e->mimeData()->urls()) {
    const QString path = url.toLocalFile();
    if (path.endsWith(".dlproj"))
      openProject(path);
    else if (session_->hasProject())
      addSequencePath(path);
    else
      showError(tr("Open or create a project before adding sequences."));
  }
}

void MainWindow::showError(const QString& message) {
  statusBar()->showMessage(message, 10000);
  if (qApp->property("dynalabel.testing").toBool()) return;  // no modal boxes in automated tests
  QMessageBox::warning(this, tr("dynalabel"), message);
}

void MainWindow::updateTitle() {
  QString title = tr("dynalabel");
  if (session_->hasProject())
    title = tr("%1 — %2").arg(QFileInfo(session_->projectPath()).fileName(), title);
  setWindowTitle(title);
}

void MainWindow::showEvent(QShowEvent* e) {
  QMainWindow::showEvent(e);
  if (!tabs_checked_) {
    tabs_checked_ = true;
    // After the layout is known (a restored one too): widen a dock area whose tab titles do not
    // fit ("Bearbeitu..." in German); never narrower than the user left it.
    QTimer::singleShot(0, this, [this] { fitDockTabs(); });
  }
}

void MainWindow::fitDockTabs() {
  auto tabs_width = [this](const QList<QDockWidget*>& docks) {
    int width = 0;
    for (QDockWidget* d : docks) width += fontMetrics().horizontalAdvance(d->windowTitle()) + 40;
    return width;
  };
  for (QDockWidget* first :
       {static_cast<QDockWidget*>(sets_dock_), static_cast<QDockWidget*>(review_dock_)}) {
    QList<QDockWidget*> group = tabifiedDockWidgets(first);
    group.prepend(first);
    const int needed = tabs_width(group);
    if (first->width() < needed) resizeDocks({first}, {needed}, Qt::Horizontal);
  }
}

void MainWindow::closeEvent(QCloseEvent* e) {
  QSettings settings;
  settings.setValue("window/geometry", saveGeometry());
  settings.setValue("window/state", saveState(kLayoutVersion));
  // Running jobs are cancelled; what they stored stays in the project.
  runner_->waitForAll();
  e->accept();
}

}  // namespace dynalabel::ui
