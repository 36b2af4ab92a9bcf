#include "panels/HistogramPanel.h"

#include <QLabel>
#include <QVBoxLayout>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "ProjectModel.h"
#include "cropcloud/geo.h"
#include "cropcloud/heights.h"
#include "cropcloud/units.h"
#include "jobs/SelectionResults.h"

using namespace QtCharts;

namespace cc::ui {
namespace {
// Bins: about the square root of the count (Rice-like), between 12 and 60 so the shape reads at dock size.
int binCount(size_t n) { return std::clamp(static_cast<int>(std::sqrt(double(n))), 12, 60); }

const QColor kLineColours[] = {QColor(31, 119, 180), QColor(44, 160, 44),  QColor(255, 127, 14), QColor(214, 39, 40),
                               QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(23, 190, 207)};
}  // namespace

HistogramPanel::HistogramPanel(ProjectModel* model, SelectionResults* results, QWidget* parent)
    : QWidget(parent), model_(model), results_(results) {
  chart_ = new QChart;
  // A chart legend elides its entries at dock width: the percentiles are listed, colour-keyed, above the chart.
  chart_->legend()->hide();
  chart_->setMargins(QMargins(4, 4, 4, 4));
  chart_->setBackgroundRoundness(0);
  view_ = new QChartView(chart_, this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumHeight(200);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(note_);
  layout->addWidget(view_, 1);
  connect(model_, &ProjectModel::selectedSelectionChanged, this, [this](int i) { if (i >= 0) follow(Subject::Selection); else refresh(); });
  connect(model_, &ProjectModel::selectedPlotChanged, this, [this](int i) { if (i >= 0) follow(Subject::Plot); else refresh(); });
  connect(model_, &ProjectModel::selectedTreeChanged, this, [this](int i) { if (i >= 0) follow(Subject::Tree); else refresh(); });
  connect(results_, &SelectionResults::resultsChanged, this, &HistogramPanel::refresh);
  connect(model_, &ProjectModel::zrefChanged, this, &HistogramPanel::refresh);
  connect(model_, &ProjectModel::treesChanged, this, &HistogramPanel::refresh);
  connect(model_, &ProjectModel::plotGridChanged, this, &HistogramPanel::refresh);
  refresh();
}

QString HistogramPanel::title() const { return title_; }

void HistogramPanel::follow(Subject s) {
  subject_ = s;
  refresh();
}

void HistogramPanel::refresh() {
  const std::vector<double> reported = HeightStatsParams{}.percentiles;
  auto withLines = [&](std::vector<float> h, const QString& title) {
    std::vector<float> work = h;
    const std::vector<double> v = percentilesLinear(work, reported);
    std::vector<std::pair<double, double>> lines;
    for (size_t i = 0; i < v.size(); ++i) lines.emplace_back(reported[i], v[i]);
    draw(std::move(h), std::move(lines), title);
  };
  if (!model_->hasMap()) return draw({}, {}, tr("Open a map, then pick a selection, plot or tree."));
  if (subject_ == Subject::Selection) {
    const int i = model_->selectedSelection();
    const auto& sel = model_->project().selections;
    if (i < 0 || i >= static_cast<int>(sel.size())) return draw({}, {}, tr("No selection picked."));
    const QString name = QString::fromStdString(sel[i].name);
    auto r = results_->result(i);
    if (!r || r->heightsM.empty())
      return draw({}, {}, tr("%1: run Percentile heights (Selection dock) to see its heights.").arg(name));
    if (!r->hasStats) return withLines(r->heightsM, tr("%1: heights above %2").arg(name, QString::fromStdString(r->groundName)));
    std::vector<std::pair<double, double>> lines;
    for (size_t k = 0; k < r->stats.percentiles.size(); ++k) lines.emplace_back(r->stats.percentiles[k], r->stats.valuesM[k]);
    return draw(r->heightsM, lines, tr("%1: heights above %2").arg(name, QString::fromStdString(r->groundName)));
  }
  if (subject_ == Subject::None) return draw({}, {}, tr("Pick a selection, a plot (Plots table) or a tree (Trees table)."));
  const std::vector<float>& all = model_->heights();
  if (all.empty()) return draw({}, {}, tr("Set a z-ref (Z-ref panel) to see heights of plots and trees."));
  const Map& m = *model_->map();
  std::vector<float> h;
  if (subject_ == Subject::Plot) {
    const auto& plots = model_->plotTable().plots;
    const int i = model_->selectedPlot();
    if (i < 0 || i >= static_cast<int>(plots.size())) return draw({}, {}, tr("No plot picked."));
    const PlotCell& c = plots[i].cell;
    for (uint32_t k : pointsInPolygon(m, allIndices(m), Polygon{{c.corners.begin(), c.corners.end()}, {}})) h.push_back(all[k]);
    return withLines(std::move(h), tr("Plot %1: heights above the z-ref").arg(QString::fromStdString(c.id)));
  }
  const auto& trees = model_->project().trees;
  const int i = model_->selectedTree();
  if (i < 0 || i >= static_cast<int>(trees.size())) return draw({}, {}, tr("No tree picked."));
  const Eigen::Vector2d c = trees[i].centre - m.offset.head<2>();
  // Canopy points only, as the trees table measures them: inside the cylinder and above its canopy threshold.
  const double minH = model_->canopyMinHeightM();
  model_->loaded().index->forEachInDisc(c.x(), c.y(), trees[i].radiusM, [&](uint32_t k) {
    if (all[k] > minH) h.push_back(all[k]);
  });
  const auto& rows = model_->treeMetrics().trees;
  const QString label = i < static_cast<int>(rows.size()) ? QString("F%1 T%2").arg(rows[i].furrow).arg(rows[i].tree)
                                                          : QString::number(i + 1);
  if (h.empty()) return draw({}, {}, tr("Tree %1 has no canopy point above %2 m.").arg(label).arg(minH));
  withLines(std::move(h), tr("Tree %1: canopy heights above the z-ref").arg(label));
}

void HistogramPanel::draw(std::vector<float> heights, std::vector<std::pair<double, double>> lines,
                          const QString& title) {
  chart_->removeAllSeries();
  for (QAbstractAxis* a : chart_->axes()) {
    chart_->removeAxis(a);
    delete a;
  }
  counts_.clear();
  lines_ = std::move(lines);
  title_ = title;
  note_->setTextFormat(Qt::PlainText);
  note_->setText(title);
  heights.erase(std::remove_if(heights.begin(), heights.end(), [](float v) { return !std::isfinite(v); }), heights.end());
  if (heights.empty()) return;
  QStringList keys;
  for (size_t k = 0; k < lines_.size(); ++k)
    keys << QString("<span style='color:%1'><b>p%2</b></span>&nbsp;%3")
                .arg(kLineColours[k % (sizeof kLineColours / sizeof kLineColours[0])].name())
                .arg(lines_[k].first)
                .arg(lines_[k].second, 0, 'f', 3);
  note_->setTextFormat(Qt::RichText);
  const QString unit = model_->hasMap() ? QString::fromStdString(crsLengthUnit(model_->map()->crs).symbol) : "m";
  note_->setText(tr("%1, %L2 points<br>%3 %4").arg(title.toHtmlEscaped()).arg(heights.size()).arg(keys.join("&nbsp; ")).arg(unit));
  const auto [lo, hi] = std::minmax_element(heights.begin(), heights.end());
  const int bins = binCount(heights.size());
  binStart_ = *lo;
  binWidth_ = std::max(1e-6, double(*hi - *lo)) / bins;
  counts_.assign(static_cast<size_t>(bins), 0);
  for (float v : heights) ++counts_[static_cast<size_t>(std::min(bins - 1, int((v - binStart_) / binWidth_)))];
  const int peak = *std::max_element(counts_.begin(), counts_.end());

  // Bars as one stepped area: cheap for Qt Charts and crisp at any size.
  auto* upper = new QLineSeries;
  auto* lower = new QLineSeries;
  for (int b = 0; b < bins; ++b) {
    const double x0 = binStart_ + b * binWidth_, x1 = x0 + binWidth_;
    upper->append(x0, 0), upper->append(x0, counts_[b]), upper->append(x1, counts_[b]), upper->append(x1, 0);
  }
  lower->append(binStart_, 0), lower->append(binStart_ + bins * binWidth_, 0);
  auto* area = new QAreaSeries(upper, lower);
  area->setName(tr("%L1 points").arg(heights.size()));
  area->setColor(QColor(150, 170, 190));
  area->setBorderColor(QColor(90, 105, 125));
  chart_->addSeries(area);
  auto* x = new QValueAxis;
  x->setTitleText(tr("Height (%1)").arg(unit));
  // As many ticks as labels fit in the dock (about 55 px each), with the decimals their step needs: fixed two
  // decimals and six ticks were cut to "14..." "22..." in a dock 220 px wide over a 30 m forest.
  x->setTickCount(std::clamp(view_->width() / 55, 3, 6));
  x->setRange(binStart_, binStart_ + bins * binWidth_);
  x->applyNiceNumbers();
  const double step = (x->max() - x->min()) / std::max(1, x->tickCount() - 1);
  x->setLabelFormat(QString("%.%1f").arg(step > 0 ? std::clamp(-int(std::floor(std::log10(step) + 1e-9)), 0, 4) : 2));
  auto* y = new QValueAxis;
  y->setTitleText(tr("Points"));
  y->setLabelFormat("%d");
  y->setRange(0, peak * 1.08);
  y->applyNiceNumbers();
  chart_->addAxis(x, Qt::AlignBottom);
  chart_->addAxis(y, Qt::AlignLeft);
  area->attachAxis(x);
  area->attachAxis(y);
  for (size_t k = 0; k < lines_.size(); ++k) {
    auto* line = new QLineSeries;
    line->setName(QString("p%1 %2").arg(lines_[k].first).arg(lines_[k].second, 0, 'f', 3));
    line->append(lines_[k].second, 0);
    line->append(lines_[k].second, peak * 1.08);
    QPen pen(kLineColours[k % (sizeof kLineColours / sizeof kLineColours[0])]);
    pen.setWidthF(1.6);
    pen.setStyle(Qt::DashLine);
    line->setPen(pen);
    chart_->addSeries(line);
    line->attachAxis(x);
    line->attachAxis(y);
  }
}

}  // namespace cc::ui
