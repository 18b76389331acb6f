// The English plural forms are built in and installed for any locale without a translation of its
// own: counts read "1 curve", "3 curves", never "(s)" — in the GUI's strings and the core's alike.
#include "Translations.h"

#include <QCoreApplication>
#include <QTest>

class TestTranslations : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void englishPluralsForALocaleWithoutItsOwnTranslation()
    {
        QCOMPARE(imulab::ui::installTranslations(QLocale(QLocale::German, QLocale::Germany)), QStringLiteral("en"));
        const auto tr = [](const char *context, const char *text, int n) {
            return QCoreApplication::translate(context, text, nullptr, n);
        };
        QCOMPARE(tr("imulab::ui::AllanView", "%n curve(s) computed", 1), QStringLiteral("1 curve computed"));
        QCOMPARE(tr("imulab::ui::AllanView", "%n curve(s) computed", 3), QStringLiteral("3 curves computed"));
        QCOMPARE(tr("imulab::ui::SixPositionPositionsPage", "Resumed: %n position(s) acquired earlier are in the store.", 1),
                 QStringLiteral("Resumed: 1 position acquired earlier is in the store."));
        QCOMPARE(tr("imulab::ui::SixPositionPositionsPage", "Resumed: %n position(s) acquired earlier are in the store.", 4),
                 QStringLiteral("Resumed: 4 positions acquired earlier are in the store."));
        QCOMPARE(tr("imulab::ui::AcquisitionStatus", "%Ln frame(s)", 1), QStringLiteral("1 frame"));
        QCOMPARE(tr("imulab::ui::AcquisitionStatus", "%Ln frame(s)", 12), QStringLiteral("12 frames"));
        QVERIFY(tr("imulab::store::UnitRepository",
                   "unit %1 has %n stored result(s) (%2); results are never deleted, so the unit and its sessions stay", 1)
                    .contains(QStringLiteral("has 1 stored result (")));
    }
};

QTEST_GUILESS_MAIN(TestTranslations)
#include "tst_translations.moc"
