// png_check FILE.png...: fails (exit 1, a line on stderr) unless each file is a readable PNG of at least 640 x 400
// pixels of which at least 1 % are clearly coloured. The view's background is a grey-blue gradient, so a render
// that lost its points (blank, black, or the background alone) has almost no coloured pixels.
#include <QGuiApplication>
#include <QImage>
#include <algorithm>
#include <cstdio>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: png_check FILE.png...\n");
    return 1;
  }
  int bad = 0;
  for (int a = 1; a < argc; ++a) {
    const QImage img = QImage(QString::fromLocal8Bit(argv[a])).convertToFormat(QImage::Format_RGB32);
    if (img.isNull() || img.width() < 640 || img.height() < 400) {
      std::fprintf(stderr, "png_check: %s: not a PNG of at least 640 x 400\n", argv[a]);
      ++bad;
      continue;
    }
    size_t coloured = 0;
    for (int y = 0; y < img.height(); ++y) {
      const QRgb* row = reinterpret_cast<const QRgb*>(img.constScanLine(y));
      for (int x = 0; x < img.width(); ++x) {
        const int r = qRed(row[x]), g = qGreen(row[x]), b = qBlue(row[x]);
        if (std::max({r, g, b}) - std::min({r, g, b}) > 60) ++coloured;
      }
    }
    const double share = double(coloured) / (double(img.width()) * img.height());
    if (share < 0.01) {
      std::fprintf(stderr, "png_check: %s: only %.2f %% coloured pixels: blank render?\n", argv[a], 100 * share);
      ++bad;
    }
  }
  return bad == 0 ? 0 : 1;
}
