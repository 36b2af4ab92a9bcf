// Issue 15's done-when: one project, one set of numbers. For each z-ref mode (none: the field ground; a level;
// picked soil points; a fitted model) the desktop app measures trees, furrows, detected plots, selections and plot
// growth with its hand comparison, exports them, saves the project; `cropcloud-cli run` on the saved project and
// the subcommand that computes each table (`trees`, `heights --grid`, `growth --grid`) with the same z-ref flags
// write the same bytes. The GUI's numbers are also checked against the generator's plot heights, so the three
// cannot agree on a wrong table.
#pragma once
#include <QObject>

namespace cc::test {

class OneSetOfNumbersTest : public QObject {
  Q_OBJECT
 private slots:
  void exportsEqualRunAndSubcommands_data();
  void exportsEqualRunAndSubcommands();
};

}  // namespace cc::test
