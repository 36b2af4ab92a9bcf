#include "jobs/MapAlignment.h"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLineEdit>
#include <QUndoStack>
#include <memory>

#include "ProjectModel.h"
#include "commands/GrowthCommands.h"
#include "cropcloud/error.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "jobs/JobRunner.h"

namespace cc::ui {
namespace {
QString fileName(const std::string& path) { return QFileInfo(QString::fromStdString(path)).fileName(); }
}  // namespace

MapAligner::MapAligner(ProjectModel* model, JobRunner* jobs, QWidget* dialogParent)
    : QObject(dialogParent), model_(model), jobs_(jobs), dialogParent_(dialogParent) {}

std::vector<int> MapAligner::parseClasses(const QString& text) {
  std::vector<int> out;
  for (const QString& part : text.split(',', Qt::SkipEmptyParts)) {
    bool ok = false;
    const int c = part.trimmed().toInt(&ok);
    if (!ok || c < 0 || c > 255)
      throwUsage("classes", "'" + part.trimmed().toStdString() + "' is not a LAS class number (0-255)",
                 "give classes such as 2 (ground) or 2, 6, or leave the field empty for every point");
    out.push_back(c);
  }
  return out;
}

QString MapAligner::describe(const IcpResult& r, const Eigen::Vector3d& pivot) {
  const Eigen::Matrix3d rot = r.transform.topLeftCorner<3, 3>();
  const Eigen::Vector3d shift = rot * pivot + r.transform.topRightCorner<3, 1>() - pivot;
  const Eigen::Vector3d rpy = rpyDegFromRotation(rot);
  QString text = QObject::tr("RMS %1 mm (before %2 mm), %3 iterations%4, %5 % of %6 samples paired.\n"
                             "Shift %7, %8, %9 m at the first map's centre; rotation %10° (roll %11, pitch %12, "
                             "yaw %13).")
                     .arg(r.rmsM * 1000, 0, 'f', 1)
                     .arg(r.initialRmsM * 1000, 0, 'f', 1)
                     .arg(r.iterations)
                     .arg(r.converged ? QString() : QObject::tr(" (not converged)"))
                     .arg(r.inlierFraction * 100, 0, 'f', 0)
                     .arg(r.samples)
                     .arg(shift.x(), 0, 'f', 3)
                     .arg(shift.y(), 0, 'f', 3)
                     .arg(shift.z(), 0, 'f', 3)
                     .arg(rotationAngleDeg(r.transform), 0, 'f', 3)
                     .arg(rpy.x(), 0, 'f', 3)
                     .arg(rpy.y(), 0, 'f', 3)
                     .arg(rpy.z(), 0, 'f', 3);
  if (r.constraint < 1e-3)
    text += QObject::tr("\nThe points do not constrain every direction (a flat field cannot fix x, y or the "
                        "heading): those were left as they started.");
  return text;
}

QString MapAligner::matrixText(const Eigen::Matrix4d& t) {
  QString text = QObject::tr("Transform (original frame, x' = R x + t):");
  for (int i = 0; i < 3; ++i)
    text += QString("\n%1  %2  %3  %4")
                .arg(t(i, 0), 11, 'f', 8)
                .arg(t(i, 1), 11, 'f', 8)
                .arg(t(i, 2), 11, 'f', 8)
                .arg(t(i, 3), 14, 'f', 4);
  return text;
}

void MapAligner::requestAlign(int index) {
  QDialog dialog(dialogParent_);
  dialog.setWindowTitle(tr("Align to first map"));
  auto* points = new QComboBox(&dialog);
  points->addItem(tr("the classes below (empty = every point)"), QString());
  for (const std::string& m : groundMethodNames())
    points->addItem(tr("the ground the %1 model finds in each map").arg(QString::fromStdString(m)),
                    QString::fromStdString(m));
  points->setToolTip(tr("A growing crop's canopy differs between flights, its soil does not: align on the ground "
                        "(its class, or the ground a model finds when the files carry no classes)"));
  auto* classes = new QLineEdit(&dialog);
  classes->setPlaceholderText(tr("every point"));
  classes->setToolTip(tr("LAS classes to align on, e.g. 2 (ground) for a growing crop; empty = every point"));
  auto* distance = new QDoubleSpinBox(&dialog);
  distance->setRange(0.01, 50);
  distance->setDecimals(2);
  distance->setSuffix(" m");
  distance->setValue(AlignOptions{}.maxDistanceM);
  distance->setToolTip(tr("Points farther than this from the first map are never paired"));
  auto* coarse = new QComboBox(&dialog);
  coarse->addItem(tr("none (the maps are within the pairing distance)"), int(CoarseAlignment::None));
  coarse->addItem(tr("centroid (move the map's centre onto the first map's)"), int(CoarseAlignment::Centroid));
  coarse->addItem(tr("ground level (z only)"), int(CoarseAlignment::GroundLevel));
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* form = new QFormLayout(&dialog);
  form->addRow(tr("Align on:"), points);
  form->addRow(tr("Classes:"), classes);
  connect(points, qOverload<int>(&QComboBox::currentIndexChanged), classes,
          [points, classes] { classes->setEnabled(points->currentData().toString().isEmpty()); });
  form->addRow(tr("Pairing distance:"), distance);
  form->addRow(tr("Coarse start:"), coarse);
  form->addRow(buttons);
  if (dialog.exec() != QDialog::Accepted) return;
  AlignOptions o;
  try {
    o.classes = parseClasses(classes->text());
  } catch (const Error& e) {
    emit failed(tr("Align to first map"), QString::fromStdString(e.what()));
    return;
  }
  o.groundMethod = points->currentData().toString().toStdString();
  if (!o.groundMethod.empty()) o.classes.clear();
  o.maxDistanceM = distance->value();
  o.coarse = static_cast<CoarseAlignment>(coarse->currentData().toInt());
  align(index, o);
}

void MapAligner::align(int index, const AlignOptions& options) {
  const Project& p = model_->project();
  if (index < 1 || index >= int(p.mapPaths.size())) {
    emit failed(tr("Align to first map"), tr("Pick a dated map other than the first: the first is the reference."));
    return;
  }
  const std::vector<std::string> paths = model_->readableMapPaths();
  const std::string refPath = paths[0], movPath = paths[size_t(index)], movName = p.mapPaths[size_t(index)];
  // The first map is the one on show: its loaded copy is reused rather than read again.
  std::shared_ptr<const Map> shown = model_->map();
  IcpParams params;
  params.maxCorrespondenceM = options.maxDistanceM;
  params.coarse = options.coarse;
  const std::vector<int> classes = options.classes;
  const std::string ground = options.groundMethod;
  ReadOptions refRead, movRead;  // each map in the unit the project declares for it
  if (p.mapUnits.size() == p.mapPaths.size()) refRead.units = p.mapUnits[0], movRead.units = p.mapUnits[size_t(index)];
  jobs_->run<IcpResult>(
      tr("Aligning %1 to %2").arg(fileName(movPath), fileName(refPath)),
      [=](Progress& progress) {
        const std::shared_ptr<const Map> ref =
            shown ? shown : std::make_shared<const Map>(readMap(refPath, refRead, progress));
        const Map mov = readMap(movPath, movRead, progress);
        if (mov.empty()) throwInput(movPath, "the map holds no points");
        auto pointsOf = [&](const Map& m, const std::string& path) {
          return ground.empty() ? pointsOfClasses(m, classes, path) : groundPointsOf(m, ground, path, progress);
        };
        return alignIcp(*ref, pointsOf(*ref, refPath), mov, pointsOf(mov, movPath), params, progress);
      },
      [this, index, movName, refPath, shown](IcpResult& r) {
        const Project& now = model_->project();
        if (index >= int(now.mapPaths.size()) || now.mapPaths[size_t(index)] != movName) return;  // list changed
        const QString title = tr("Align %1 to the first map").arg(fileName(movName));
        if (!r.converged) {
          emit failed(title, tr("ICP did not converge in %1 iterations (RMS %2 mm): the maps may be too far apart. "
                                "Try a coarse start, a larger pairing distance or stable classes only (2 = ground). "
                                "Nothing was changed.")
                                 .arg(r.iterations)
                                 .arg(r.rmsM * 1000, 0, 'f', 1));
          return;
        }
        if (r.inlierFraction < kMinAlignInlierFraction) {
          emit failed(title, tr("Only %1 % of the map's points found a partner in the first map: they overlap too "
                                "little to trust the alignment. Nothing was changed.")
                                 .arg(r.inlierFraction * 100, 0, 'f', 0));
          return;
        }
        const Bounds b = shown ? originalBounds(*shown) : Bounds{};
        const Eigen::Vector3d pivot = shown ? Eigen::Vector3d(0.5 * (b.min + b.max)) : Eigen::Vector3d::Zero();
        model_->undoStack()->push(new SetMapTransformCommand(model_, index, r.transform, title));
        emit aligned(index, describe(r, pivot));
      },
      [this](const QString& message) { emit failed(tr("Align to first map"), message); });
}

}  // namespace cc::ui
