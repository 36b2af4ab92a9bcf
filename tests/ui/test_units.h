// Map units in the desktop app (issue 14): a file without a unit that looks like millimetres makes the app ask,
// the answer is read into the map (the scale bar and tables read right) and kept in the project, a reopened
// project does not ask again, File > Map unit changes it; a field map is not asked about; an RGB map opens
// coloured by RGB; length columns get the decimals of the map's scale.
#pragma once
#include <QObject>

namespace cc::test {

class UnitsTest : public QObject {
  Q_OBJECT
 private slots:
  void millimetreScanIsAskedReadAndKeptInTheProject();
  void fieldMapIsNotAskedAbout();
  void rgbMapOpensColouredByRgb();
  void lengthColumnsGetTheScalesDecimals();
};

}  // namespace cc::test
