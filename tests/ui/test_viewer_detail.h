// The viewer's level of detail on a map the point layer treats as large: at rest it draws only the front-most
// points, and that picture must match drawing every point; while the camera moves the decimated subset is drawn,
// and full detail comes back by itself once the camera stops.
#pragma once
#include <QObject>

namespace cc::test {

class ViewerDetailTest : public QObject {
  Q_OBJECT
 private slots:
  void frontPointsLookLikeEveryPoint();
  void frontPointsLookLikeEveryPointWithHiddenPoints();
  void movingDrawsDecimatedThenFullDetailReturns();
  void categoryColoursFollowTheLabels();
};

}  // namespace cc::test
