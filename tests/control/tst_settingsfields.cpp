// The controller's own disarm rule (SettingsFields) and the metadata the editor
// shows (controller.json requiresDisarmed) must say the same thing.

#include "core/control/ControllerParameters.h"
#include "core/control/SettingsFields.h"

#include <QtTest>

using namespace sare::control;

class TestSettingsFields : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void testEveryMetadataKeyHasAFieldWithTheSameDisarmRule();
    void testDiffNamesOnlyChangedFields();
    void testSafetySupervisionNeedsDisarm();
};

void TestSettingsFields::testEveryMetadataKeyHasAFieldWithTheSameDisarmRule()
{
    const ControllerParameters metadata = ControllerParameters::loadBuiltIn();
    QCOMPARE(qsizetype(settingFields().size()), metadata.parameters().size());
    for (const SettingField &f : settingFields()) {
        const ParameterInfo *info = metadata.find(QLatin1String(f.key));
        QVERIFY2(info, f.key);
        QVERIFY2(info->requiresDisarmed == !f.tunableWhileArmed, f.key);
    }
}

void TestSettingsFields::testDiffNamesOnlyChangedFields()
{
    ControllerSettings a;
    ControllerSettings b = a;
    QCOMPARE(changedSettings(a, b), SettingsMask(0));
    b.linkErrorThreshold = 9;
    b.extensionDropPct = 3.0;
    const SettingsMask changed = changedSettings(a, b);
    QStringList keys;
    for (std::size_t i = 0; i < settingFields().size(); ++i)
        if (changed & (SettingsMask(1) << i))
            keys << QLatin1String(settingFields()[i].key);
    QCOMPARE(keys,
             (QStringList{QStringLiteral("link_error_threshold"), QStringLiteral("extension_drop_pct")}));
    QVERIFY((changed & settingsNeedingDisarm()) != 0); // the link threshold supervises
}

void TestSettingsFields::testSafetySupervisionNeedsDisarm()
{
    for (const char *key :
         {"sensor_timeout_ms", "status_timeout_ms", "line_pressure_limit_mpa", "thrust_limit_n",
          "activation_pressure_kpa", "max_stroke_mm", "sensor_valid_min_kpa"}) {
        bool found = false;
        for (const SettingField &f : settingFields())
            if (QByteArray(f.key) == key) {
                found = true;
                QVERIFY2(!f.tunableWhileArmed, key);
            }
        QVERIFY2(found, key);
    }
}

QTEST_GUILESS_MAIN(TestSettingsFields)
#include "tst_settingsfields.moc"
