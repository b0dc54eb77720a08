#include "ts_audit.h"

#include <QFile>
#include <QXmlStreamReader>

#include <algorithm>
#include <functional>

namespace nf::test {
namespace {

struct Message {
    QString context;
    QString source;
    QString type;              // the <translation type="..."> attribute
    QStringList translations;  // the text, or one entry per <numerusform>
};

// Calls `onMessage` for every <message>; returns the XML error, empty if none.
QString forEachMessage(const QString& path, QString* language, const std::function<void(const Message&)>& onMessage) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
    QXmlStreamReader xml(&file);
    QString context;
    Message message;
    bool inMessage = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const auto name = xml.name();
            if (name == QLatin1String("TS")) {
                if (language) *language = xml.attributes().value(QLatin1String("language")).toString();
            } else if (name == QLatin1String("context")) {
                context.clear();
            } else if (name == QLatin1String("name") && !inMessage) {
                context = xml.readElementText();
            } else if (name == QLatin1String("message")) {
                inMessage = true;
                message = Message{context, {}, {}, {}};
            } else if (inMessage && name == QLatin1String("source")) {
                message.source = xml.readElementText();
            } else if (inMessage && name == QLatin1String("translation")) {
                message.type = xml.attributes().value(QLatin1String("type")).toString();
                // Plain text, or <numerusform> children (collected below as they come).
                QString text;
                while (!xml.atEnd()) {
                    xml.readNext();
                    if (xml.isCharacters()) text += xml.text();
                    else if (xml.isStartElement() && xml.name() == QLatin1String("numerusform"))
                        message.translations << xml.readElementText();
                    else if (xml.isStartElement()) xml.skipCurrentElement();
                    else if (xml.isEndElement() && xml.name() == QLatin1String("translation")) break;
                }
                if (message.translations.isEmpty()) message.translations << text;
            }
        } else if (xml.isEndElement() && xml.name() == QLatin1String("message")) {
            inMessage = false;
            onMessage(message);
        }
    }
    if (xml.hasError()) return QStringLiteral("%1:%2: %3").arg(path).arg(xml.lineNumber()).arg(xml.errorString());
    return {};
}

}  // namespace

TsAudit auditTs(const QString& path) {
    TsAudit audit;
    audit.xmlError = forEachMessage(path, &audit.language, [&audit](const Message& m) {
        ++audit.messages;
        const QString where = QStringLiteral("%1 / \"%2\": ").arg(m.context, m.source);
        if (m.type == QLatin1String("unfinished")) audit.problems << where + QStringLiteral("unfinished");
        else if (m.type == QLatin1String("vanished"))
            audit.problems << where + QStringLiteral("vanished (no longer in the sources)");
        else if (m.type == QLatin1String("obsolete"))
            audit.problems << where + QStringLiteral("obsolete (no longer in the sources)");
        else if (m.translations.isEmpty() || std::any_of(m.translations.begin(), m.translations.end(),
                                                         [](const QString& t) { return t.trimmed().isEmpty(); }))
            audit.problems << where + QStringLiteral("empty translation");
    });
    return audit;
}

QString tsTranslation(const QString& path, const QString& context, const QString& source) {
    QString found;
    forEachMessage(path, nullptr, [&](const Message& m) {
        if (found.isNull() && m.context == context && m.source == source && !m.translations.isEmpty())
            found = m.translations.first();
    });
    return found;
}

}  // namespace nf::test
