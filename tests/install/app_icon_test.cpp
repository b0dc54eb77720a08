// The window icon: every hicolor size is embedded, and the pixels are those of the SVG drawing
// (colours read from resources/icons/northfinder.svg, not from the renderer's output).
#include <gtest/gtest.h>

#include <QGuiApplication>
#include <QImage>
#include <QPixmap>

#include "resources/app_icon.h"

namespace {

// |a − b| per channel, for antialiasing-free points well inside a shape.
bool near(QColor got, QColor want, int tolerance) {
    return std::abs(got.red() - want.red()) <= tolerance && std::abs(got.green() - want.green()) <= tolerance &&
           std::abs(got.blue() - want.blue()) <= tolerance && got.alpha() == 255;
}

TEST(AppIcon, EmbedsEveryHicolorSize) {
    const QIcon icon = nf::res::applicationIcon();
    ASSERT_FALSE(icon.isNull());
    const QList<QSize> sizes = icon.availableSizes();
    for (int s : {16, 22, 24, 32, 48, 64, 128, 256}) EXPECT_TRUE(sizes.contains(QSize(s, s))) << s << " px missing";
    EXPECT_EQ(sizes.size(), 8);
}

TEST(AppIcon, LargestSizeShowsTheDrawing) {
    const QImage image = nf::res::applicationIcon().pixmap(QSize(256, 256)).toImage();
    ASSERT_EQ(image.size(), QSize(256, 256));
    // Outside the dial (corner): transparent.
    EXPECT_EQ(qAlpha(image.pixel(2, 2)), 0);
    // The hub at the centre: #dfe7ef.
    EXPECT_TRUE(near(image.pixelColor(128, 128), QColor(0xdf, 0xe7, 0xef), 3))
        << qPrintable(image.pixelColor(128, 128).name());
    // Inside the north (red) half of the needle, above the hub: #ef3b36.
    EXPECT_TRUE(near(image.pixelColor(128, 90), QColor(0xef, 0x3b, 0x36), 3))
        << qPrintable(image.pixelColor(128, 90).name());
    // Inside the south (light) half: #eef2f6.
    EXPECT_TRUE(near(image.pixelColor(128, 160), QColor(0xee, 0xf2, 0xf6), 3))
        << qPrintable(image.pixelColor(128, 160).name());
    // The dial between the needle and the laser path is the dark gradient (blue dominant).
    const QColor dial = image.pixelColor(100, 170);
    EXPECT_GT(dial.blue(), dial.red() + 40) << qPrintable(dial.name());
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);  // QIcon renders pixmaps only with a GUI application
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
