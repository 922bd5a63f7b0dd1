// GUI view speed under the machine's OpenGL (Xvfb + Mesa here): the app's 3D view against a
// bare VTK render of the same points at the same window size in the same run, the aggregated
// view (20 scans) with and without its level of detail, the data update of a brush stroke, and
// opening a 1,000-scan sequence. Run: xvfb-run -a -s "-screen 0 1600x1000x24" bench_view
#include <filesystem>

#include <benchmark/benchmark.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QTemporaryDir>

#include "core/io/kitti_files.hpp"
#include "core/scan/sequence.hpp"
#include "core/sim/simulate_sequence.hpp"
#include "core/store/project.hpp"
#include "ui/session/project_session.hpp"
#include "ui/views/point_cloud_view.hpp"

namespace {
using namespace dynalabel;
namespace fs = std::filesystem;
constexpr int kWidth = 1200, kHeight = 800;

struct Fixture {
  QTemporaryDir dir;
  std::unique_ptr<ui::ProjectSession> session;
  std::unique_ptr<ui::PointCloudView> view;
  Fixture() {
    sim::SimulationConfig c;
    c.scans = 25;
    c.seed = 2;
    const auto summary = sim::simulateSequence(c, dir.filePath("sim").toStdString());
    session = std::make_unique<ui::ProjectSession>();
    session->openProject(dir.filePath("p.dlproj"), true);
    session->addSequence(QString::fromStdString(summary.sequence_path), "bench", true);
    session->setScan(24);
    view = std::make_unique<ui::PointCloudView>(*session);
    view->resize(kWidth, kHeight);
    view->show();
    QApplication::processEvents();
    view->setAggregation(1);
  }
};

std::unique_ptr<Fixture> g_fixture;  // destroyed before the QApplication
Fixture& fixture() {
  if (!g_fixture) g_fixture = std::make_unique<Fixture>();
  return *g_fixture;
}

void BM_BareVtkRender(benchmark::State& state) {
  // The same points and colours as the app shows, drawn by a bare VTK window of the same size.
  auto& f = fixture();
  const auto data = f.session->scanData();
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colors->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < data->scan.size(); ++i) {
    points->InsertNextPoint(data->world[i].x(), data->world[i].y(), data->world[i].z());
    cells->InsertNextCell(1);
    cells->InsertCellPoint(static_cast<vtkIdType>(i));
    const unsigned char c[3] = {180, 180, 190};
    colors->InsertNextTypedTuple(c);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetVerts(cells);
  poly->GetPointData()->SetScalars(colors);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetPointSize(2);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->AddActor(actor);
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  window->AddRenderer(renderer);
  window->SetSize(kWidth, kHeight);
  // The app view's camera, so both draw the same picture.
  renderer->GetActiveCamera()->DeepCopy(f.view->renderer()->GetActiveCamera());
  window->Render();
  for (auto _ : state) {
    renderer->GetActiveCamera()->Azimuth(1.0);
    window->Render();
  }
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(data->scan.size());
}
BENCHMARK(BM_BareVtkRender)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_AppCloudView(benchmark::State& state) {
  auto& f = fixture();
  f.view->setAggregation(1);
  for (auto _ : state) f.view->measureFrameRate(1);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(f.view->shownPoints());
}
BENCHMARK(BM_AppCloudView)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

void BM_Aggregated20Scans(benchmark::State& state) {
  auto& f = fixture();
  f.view->setAggregation(20);
  const bool moving = state.range(0) == 1;
  if (moving) {  // what the user sees while dragging the camera
    QMouseEvent press(QEvent::MouseButtonPress, QPointF(600, 400), QPointF(600, 400),
                      Qt::LeftButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(f.view.get(), &press);
  }
  for (auto _ : state) f.view->measureFrameRate(1);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["points"] = static_cast<double>(f.view->shownPoints());
  state.SetLabel(moving ? "camera moving (level of detail)" : "camera resting (full)");
  QMouseEvent release(QEvent::MouseButtonRelease, QPointF(600, 400), QPointF(600, 400),
                      Qt::LeftButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(f.view.get(), &release);
  f.view->setAggregation(1);
}
BENCHMARK(BM_Aggregated20Scans)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0)
    ->UseRealTime();

void BM_BrushStrokeDataUpdate(benchmark::State& state) {
  // The data side of a brush stroke: selection grows, both views recolour (GL frame excluded).
  auto& f = fixture();
  ui::Selection s;
  std::uint32_t next = 0;
  for (auto _ : state) {
    std::vector<std::uint32_t> more;
    for (int k = 0; k < 200; ++k)
      more.push_back((next += 7) % static_cast<std::uint32_t>(f.session->scanData()->scan.size()));
    s.add(more);
    f.session->setSelection(s);
  }
  state.counters["view_recolour_ms"] = f.view->lastUpdateMs();
}
BENCHMARK(BM_BrushStrokeDataUpdate)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Open1000ScanSequence(benchmark::State& state) {
  // 1,000 scans (hard links of one real-size scan): open and show the first one.
  auto& f = fixture();
  const fs::path dir = fs::path(f.dir.filePath("long").toStdString()) / "sequences" / "00";
  if (!fs::exists(dir)) {
    fs::create_directories(dir / "velodyne");
    const auto seq = openSequence(f.dir.filePath("sim").toStdString());
    const Scan s = seq->readScan(0);
    const auto bytes = io::encodeVelodyneBin(s);
    const fs::path first = dir / "velodyne" / "000000.bin";
    std::FILE* out = std::fopen(first.c_str(), "wb");
    std::fwrite(bytes.data(), 1, bytes.size(), out);
    std::fclose(out);
    std::string poses, times;
    for (int i = 0; i < 1000; ++i) {
      if (i > 0)
        fs::create_hard_link(first, dir / "velodyne" /
                                        (std::string(6 - std::to_string(i).size(), '0') +
                                         std::to_string(i) + ".bin"));
      poses += "1 0 0 " + std::to_string(0.12 * i) + " 0 1 0 0 0 0 1 0\n";
      times += std::to_string(0.1 * i) + "\n";
    }
    std::FILE* p = std::fopen((dir / "poses.txt").c_str(), "w");
    std::fputs(poses.c_str(), p);
    std::fclose(p);
    std::FILE* t = std::fopen((dir / "times.txt").c_str(), "w");
    std::fputs(times.c_str(), t);
    std::fclose(t);
  }
  int k = 0;
  for (auto _ : state) {
    ui::ProjectSession session;
    session.openProject(f.dir.filePath("open" + QString::number(k++) + ".dlproj"), true);
    session.addSequence(QString::fromStdString(dir.string()), "", false);
    benchmark::DoNotOptimize(session.scanData());
  }
}
BENCHMARK(BM_Open1000ScanSequence)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  g_fixture.reset();
  return 0;
}
