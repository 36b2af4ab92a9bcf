// A scan without soil in the desktop app (issue 14): fitting a ground model as the z-ref refuses with a dialog that
// says what to give instead, the z-ref stays unset (no height is shown over an invented ground), and a typed level
// gives the plant its true height.
#pragma once
#include <QObject>

namespace cc::test {

class SoilFreeTest : public QObject {
  Q_OBJECT
 private slots:
  void fittedGroundIsRefusedAndALevelMeasures();
};

}  // namespace cc::test
