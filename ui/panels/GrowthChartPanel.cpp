#include "panels/GrowthChartPanel.h"

#include <QColor>
#include <QComboBox>
#include <QDateTime>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QPen>
#include <QListWidget>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QDateTimeAxis>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/error.h"
#include "cropcloud/plots.h"
#include "jobs/JobRunner.h"

using namespace QtCharts;

namespace cc::ui {
namespace {
// Lines drawn when no plot or tree is selected: enough to see a trend, few enough to read the legend.
constexpr int kDefaultLines = 5;

QString subjectLabel(GrowthSubject s) {
  switch (s) {
    case GrowthSubject::Region: return QObject::tr("Region (percentiles)");
    case GrowthSubject::Plots: return QObject::tr("Plots");
    case GrowthSubject::Trees: return QObject::tr("Trees");
  }
  return {};
}

qint64 msecsOf(const std::string& isoDate) {
  return QDateTime(QDate::fromString(QString::fromStdString(isoDate), Qt::ISODate), QTime(0, 0), Qt::UTC)
      .toMSecsSinceEpoch();
}
}  // namespace

GrowthChartPanel::GrowthChartPanel(ProjectModel* model, JobRunner* jobs, QWidget* parent)
    : QWidget(parent), model_(model), jobs_(jobs) {
  subject_ = new QComboBox(this);
  statistic_ = new QComboBox(this);
  statistic_->setToolTip(tr("Statistic drawn for plots and trees"));
  compute_ = new QPushButton(tr("Compute growth"), this);
  export_ = new QPushButton(tr("Export CSV..."), this);
  status_ = new QLabel(this);
  status_->setWordWrap(true);
  auto* top = new QHBoxLayout;
  top->addWidget(subject_, 1);
  top->addWidget(statistic_);
  top->addWidget(compute_);
  top->addWidget(export_);

  regions_ = new QListWidget(this);
  regions_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  regions_->setToolTip(tr("Plots or trees to draw (none selected: the first %1)").arg(kDefaultLines));
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignRight);
  chart_->setMargins(QMargins(4, 4, 4, 4));
  chartView_ = new QChartView(chart_, this);
  chartView_->setRenderHint(QPainter::Antialiasing);
  chartView_->setMinimumHeight(180);
  auto* split = new QSplitter(this);
  split->addWidget(regions_);
  split->addWidget(chartView_);
  split->setStretchFactor(1, 4);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(status_);
  layout->addWidget(split, 1);

  connect(compute_, &QPushButton::clicked, this, &GrowthChartPanel::compute);
  connect(export_, &QPushButton::clicked, this, [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export growth table"), "growth.csv", tr("CSV (*.csv)"));
    if (!p.isEmpty()) exportCsv(p);
  });
  connect(statistic_, &QComboBox::currentTextChanged, this, &GrowthChartPanel::redraw);
  connect(regions_, &QListWidget::itemSelectionChanged, this, &GrowthChartPanel::redraw);
  connect(subject_, qOverload<int>(&QComboBox::currentIndexChanged), this, &GrowthChartPanel::invalidate);
  for (auto signal : {&ProjectModel::mapsChanged, &ProjectModel::growthRegionChanged, &ProjectModel::plotGridChanged,
                      &ProjectModel::treesChanged, &ProjectModel::parametersChanged, &ProjectModel::zrefChanged,
                      &ProjectModel::projectReset})
    connect(model_, signal, this, &GrowthChartPanel::refreshSubjects);
  connect(model_, &ProjectModel::handHeightsChanged, this, &GrowthChartPanel::redraw);
  refreshSubjects();
}

void GrowthChartPanel::refreshSubjects() {
  const QVariant before = subject_->currentData();
  {
    const QSignalBlocker block(subject_);
    subject_->clear();
    for (GrowthSubject s : projectGrowthSubjects(model_->project())) subject_->addItem(subjectLabel(s), int(s));
    const int keep = subject_->findData(before);
    if (keep >= 0) subject_->setCurrentIndex(keep);
  }
  invalidate();
}

void GrowthChartPanel::invalidate() {
  table_ = {};
  regions_->clear();
  chart_->removeAllSeries();
  for (QAbstractAxis* a : chart_->axes()) chart_->removeAxis(a), delete a;
  const bool ready = subject_->count() > 0;
  compute_->setEnabled(ready && !jobs_->busy());
  export_->setEnabled(false);
  status_->setText(ready ? tr("Press Compute growth to measure every map.")
                         : tr("Growth needs two or more maps, each with a date (File > Add dated map...), and a growth "
                              "region, a plot grid or trees."));
  emit tableChanged();
}

void GrowthChartPanel::compute() {
  if (subject_->count() == 0) return;
  const auto subject = static_cast<GrowthSubject>(subject_->currentData().toInt());
  GrowthRequest request;
  try {
    request = projectGrowthRequest(model_->project(), subject, model_->readableMapPaths());
  } catch (const Error& e) {
    emit failed(tr("Growth"), QString::fromStdString(e.what()));
    return;
  }
  compute_->setEnabled(false);
  status_->setText(tr("Measuring %1 maps...").arg(request.mapPaths.size()));
  jobs_->run<GrowthTable>(
      tr("Measuring growth over %1 maps").arg(request.mapPaths.size()),
      [request](Progress& p) { return computeGrowth(request, p); },
      [this, subject](GrowthTable& t) {
        table_ = std::move(t);
        tableSubject_ = subject;
        showTable();
        emit tableChanged();
        emit computed();
      },
      [this](const QString& msg) {
        invalidate();
        emit failed(tr("Growth"), msg);
      });
}

void GrowthChartPanel::showTable() {
  compute_->setEnabled(true);
  export_->setEnabled(true);
  {
    const QSignalBlocker a(statistic_), b(regions_);
    statistic_->clear();
    for (const std::string& s : table_.statistics) statistic_->addItem(QString::fromStdString(s));
    const int p99 = statistic_->findText("p99");
    statistic_->setCurrentIndex(p99 >= 0 ? p99 : 0);
    regions_->clear();
    for (const std::string& id : table_.regionIds) regions_->addItem(QString::fromStdString(id));
  }
  const bool perRegion = tableSubject_ != GrowthSubject::Region;
  statistic_->setEnabled(perRegion);
  regions_->setVisible(perRegion);
  status_->setText(tr("%1 region(s) over %2 dates, %3 to %4")
                       .arg(table_.regionIds.size())
                       .arg(table_.dates.size())
                       .arg(QString::fromStdString(table_.dates.front()), QString::fromStdString(table_.dates.back())));
  redraw();
}

void GrowthChartPanel::redraw() {
  chart_->removeAllSeries();
  for (QAbstractAxis* a : chart_->axes()) chart_->removeAxis(a), delete a;
  if (!hasTable()) return;
  struct Line {
    QString name;
    size_t region, stat;
  };
  std::vector<Line> lines;
  if (tableSubject_ == GrowthSubject::Region) {
    for (size_t s = 0; s < table_.statistics.size(); ++s)
      if (table_.statistics[s].rfind("p", 0) == 0) lines.push_back({QString::fromStdString(table_.statistics[s]), 0, s});
  } else {
    const size_t stat = table_.statisticIndex(statistic_->currentText().toStdString());
    for (int r = 0; r < regions_->count(); ++r)
      if (regions_->item(r)->isSelected()) lines.push_back({regions_->item(r)->text(), size_t(r), stat});
    if (lines.empty())
      for (int r = 0; r < std::min(regions_->count(), kDefaultLines); ++r)
        lines.push_back({regions_->item(r)->text(), size_t(r), stat});
  }
  auto* x = new QDateTimeAxis;
  x->setFormat("yyyy-MM-dd");
  x->setTitleText(tr("Date"));
  x->setTickCount(int(std::clamp<size_t>(table_.dates.size(), 2, 8)));
  auto* y = new QValueAxis;
  y->setTitleText(tr("Height (m)"));
  chart_->addAxis(x, Qt::AlignBottom);
  chart_->addAxis(y, Qt::AlignLeft);
  double lo = INFINITY, hi = -INFINITY;
  for (size_t k = 0; k < lines.size(); ++k) {
    const Line& l = lines[k];
    auto* series = new QLineSeries;
    series->setName(l.name);
    // Distinct hues from blue (low percentiles) to red (high): the theme's five colours would repeat.
    const int hue = lines.size() > 1 ? int(240 - 240.0 * double(k) / double(lines.size() - 1)) : 210;
    series->setColor(QColor::fromHsv(hue, 200, 200));
    series->setPointsVisible(true);
    for (size_t d = 0; d < table_.dates.size(); ++d) {
      const double h = table_.height(d, l.region, l.stat);
      if (!std::isfinite(h)) continue;
      series->append(double(msecsOf(table_.dates[d])), h);
      lo = std::min(lo, h), hi = std::max(hi, h);
    }
    chart_->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
  }
  // Seed 000's figure 4.7 draws the hand measurements above the percentile lines; a map not measured is skipped.
  const std::vector<double>& hand = model_->project().mapHandHeightsM;
  if (std::any_of(hand.begin(), hand.end(), [](double h) { return std::isfinite(h); })) {
    auto* series = new QLineSeries;
    series->setName(tr("hand"));
    QPen pen(Qt::black);
    pen.setWidthF(2);
    pen.setStyle(Qt::DashLine);
    series->setPen(pen);
    series->setPointsVisible(true);
    for (size_t d = 0; d < std::min(hand.size(), table_.dates.size()); ++d) {
      if (!std::isfinite(hand[d])) continue;
      series->append(double(msecsOf(table_.dates[d])), hand[d]);
      lo = std::min(lo, hand[d]), hi = std::max(hi, hand[d]);
    }
    chart_->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
  }
  // The axis spans the flights exactly, so evenly spaced flights (seed 000's weekly ones) fall on the ticks.
  const qint64 first = msecsOf(table_.dates.front()), last = msecsOf(table_.dates.back());
  const qint64 pad = last > first ? 0 : 12 * 3600 * 1000;
  x->setRange(QDateTime::fromMSecsSinceEpoch(first - pad, Qt::UTC), QDateTime::fromMSecsSinceEpoch(last + pad, Qt::UTC));
  if (std::isfinite(lo)) {
    const double margin = std::max(0.05 * (hi - lo), 0.01);
    y->setRange(std::min(0.0, lo - margin), hi + margin);
  }
}

bool GrowthChartPanel::exportCsv(const QString& path) {
  try {
    if (!hasTable()) throwUsage("export", "there is no growth table yet", "press Compute growth first");
    writeTextFile(path.toStdString(), growthTableCsv(table_));
    return true;
  } catch (const Error& e) {
    emit failed(tr("Export growth table"), QString::fromStdString(e.what()));
    return false;
  }
}

}  // namespace cc::ui
