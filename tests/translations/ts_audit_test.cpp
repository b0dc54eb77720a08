// The .ts checker itself, on small catalogues written here: it must accept a complete one and
// name every kind of incomplete entry.
#include <gtest/gtest.h>

#include <QFile>
#include <QTemporaryDir>

#include "ts_audit.h"

namespace {

using nf::test::auditTs;

class TsAuditTest : public ::testing::Test {
protected:
    QString write(const QString& name, const QString& body) {
        const QString path = dir.filePath(name);
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral("<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!DOCTYPE TS>\n"
                               "<TS version=\"2.1\" language=\"zh_CN\">\n%1</TS>\n")
                    .arg(body)
                    .toUtf8());
        return path;
    }
    static QString message(const QString& source, const QString& translation) {
        return QStringLiteral("<message><source>%1</source>%2</message>\n").arg(source, translation);
    }
    static QString context(const QString& name, const QString& messages) {
        return QStringLiteral("<context><name>%1</name>\n%2</context>\n").arg(name, messages);
    }
    QTemporaryDir dir;
};

TEST_F(TsAuditTest, AcceptsACompleteCatalogue) {
    const QString path =
        write("ok.ts", context("nf::ui::Panel", message("Azimuth", "<translation>方位角</translation>") +
                                                    message("Turntable", "<translation>转台</translation>")) +
                           context("nf::ui::Other",
                                   "<message numerus=\"yes\"><source>%n sample(s)</source>"
                                   "<translation><numerusform>%n 个样本</numerusform></translation></message>\n"));
    const auto audit = auditTs(path);
    EXPECT_TRUE(audit.complete()) << audit.problems.join('\n').toStdString() << audit.xmlError.toStdString();
    EXPECT_EQ(audit.language, "zh_CN");
    EXPECT_EQ(audit.messages, 3);
}

TEST_F(TsAuditTest, NamesEachIncompleteEntry) {
    const QString path =
        write("bad.ts",
              context("nf::ui::Panel", message("Azimuth", "<translation>方位角</translation>") +
                                           message("Find North", "<translation type=\"unfinished\"></translation>") +
                                           message("Half done", "<translation type=\"unfinished\">半</translation>") +
                                           message("Removed", "<translation type=\"vanished\">已删除</translation>") +
                                           message("Old", "<translation type=\"obsolete\">旧</translation>") +
                                           message("Blank", "<translation></translation>") +
                                           message("Spaces", "<translation>  </translation>")) +
                  context("nf::ui::Plural",
                          "<message numerus=\"yes\"><source>%n gap(s)</source><translation>"
                          "<numerusform></numerusform></translation></message>\n"));
    const auto audit = auditTs(path);
    EXPECT_FALSE(audit.complete());
    EXPECT_TRUE(audit.xmlError.isEmpty()) << audit.xmlError.toStdString();
    EXPECT_EQ(audit.messages, 8);
    const QStringList expected = {
        "nf::ui::Panel / \"Find North\": unfinished",
        "nf::ui::Panel / \"Half done\": unfinished",
        "nf::ui::Panel / \"Removed\": vanished (no longer in the sources)",
        "nf::ui::Panel / \"Old\": obsolete (no longer in the sources)",
        "nf::ui::Panel / \"Blank\": empty translation",
        "nf::ui::Panel / \"Spaces\": empty translation",
        "nf::ui::Plural / \"%n gap(s)\": empty translation",
    };
    EXPECT_EQ(audit.problems, expected) << audit.problems.join('\n').toStdString();
}

TEST_F(TsAuditTest, ReportsMalformedAndMissingFiles) {
    const auto broken = auditTs(write("broken.ts", "<context><name>x</name><message><source>a</source>"));
    EXPECT_FALSE(broken.complete());
    EXPECT_TRUE(broken.xmlError.contains("broken.ts")) << broken.xmlError.toStdString();

    const auto missing = auditTs(dir.filePath("nowhere.ts"));
    EXPECT_FALSE(missing.complete());
    EXPECT_TRUE(missing.xmlError.contains("nowhere.ts")) << missing.xmlError.toStdString();
}

TEST_F(TsAuditTest, LooksUpOneTranslation) {
    const QString path = write("one.ts", context("A", message("Azimuth", "<translation>方位角</translation>")) +
                                             context("B", message("Azimuth", "<translation>方位</translation>")));
    EXPECT_EQ(nf::test::tsTranslation(path, "B", "Azimuth"), QString::fromUtf8("方位"));
    EXPECT_TRUE(nf::test::tsTranslation(path, "C", "Azimuth").isNull());
}

}  // namespace
