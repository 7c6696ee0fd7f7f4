// SPDX-License-Identifier: GPL-3.0-or-later
// ProjectDocument: one place where the project changes, and signals that say so.
#include "model/presets.h"
#include "widgets/project_document.h"

#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

using namespace furrow;

namespace {

Project exampleProject()
{
    Project project;
    project.field = shiehHexagonField();
    project.machine = shiehPreset().machine;
    project.settings = shiehPreset().settings;
    return project;
}

} // namespace

class ProjectDocumentTest : public QObject {
    Q_OBJECT

private slots:
    void startsEmptyAndUnmodified();
    void setProjectAnnouncesEverything();
    void editsMarkModified();
    void displayName_data();
    void displayName();
    void savingClearsModified();
    void undoRedoEveryKindOfEdit();
    void editsMergeWithinOneSession();
    void editThatChangesNothingIsNoStep();
    void undoToSavedStateIsUnmodified();
    void openingClearsHistory();
};

void ProjectDocumentTest::startsEmptyAndUnmodified()
{
    ProjectDocument document;
    QVERIFY(document.field().boundary.empty());
    QVERIFY(!document.isModified());
    QVERIFY(document.fileName().isEmpty());
    QCOMPARE(document.displayName(), QStringLiteral("Untitled"));
}

void ProjectDocumentTest::setProjectAnnouncesEverything()
{
    ProjectDocument document;
    document.setField(Field {"scratch", {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}, std::nullopt});
    QVERIFY(document.isModified());

    QSignalSpy replaced(&document, &ProjectDocument::projectReplaced);
    QSignalSpy field(&document, &ProjectDocument::fieldChanged);
    QSignalSpy machine(&document, &ProjectDocument::machineChanged);
    QSignalSpy settings(&document, &ProjectDocument::settingsChanged);
    QSignalSpy fileName(&document, &ProjectDocument::fileNameChanged);
    QSignalSpy modified(&document, &ProjectDocument::modifiedChanged);

    // Views reset on projectReplaced before they redraw on fieldChanged.
    QStringList order;
    connect(&document, &ProjectDocument::projectReplaced, this, [&] { order << QStringLiteral("replaced"); });
    connect(&document, &ProjectDocument::fieldChanged, this, [&] { order << QStringLiteral("field"); });

    const Project project = exampleProject();
    document.setProject(project, QStringLiteral("/data/hexagon.furrow"));
    QCOMPARE(replaced.count(), 1);
    QCOMPARE(field.count(), 1);
    QCOMPARE(machine.count(), 1);
    QCOMPARE(settings.count(), 1);
    QCOMPARE(fileName.count(), 1);
    QCOMPARE(fileName.first().first().toString(), QStringLiteral("/data/hexagon.furrow"));
    QCOMPARE(modified.count(), 1);
    QCOMPARE(modified.first().first().toBool(), false);
    QCOMPARE(order, (QStringList {QStringLiteral("replaced"), QStringLiteral("field")}));

    QVERIFY(!document.isModified());
    QCOMPARE(document.field().boundary.size(), std::size_t(6));
    QCOMPARE(document.field().boundary[4], Vec2(95.0, 10.0));
    QCOMPARE(document.machine().implementWidth, project.machine.implementWidth);
    QCOMPARE(document.fileName(), QStringLiteral("/data/hexagon.furrow"));
}

void ProjectDocumentTest::editsMarkModified()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QSignalSpy field(&document, &ProjectDocument::fieldChanged);
    QSignalSpy machine(&document, &ProjectDocument::machineChanged);
    QSignalSpy settings(&document, &ProjectDocument::settingsChanged);
    QSignalSpy modified(&document, &ProjectDocument::modifiedChanged);
    QSignalSpy name(&document, &ProjectDocument::nameChanged);

    Field moved = document.field();
    moved.boundary[1] = Vec2(90.0, 140.0);
    document.setField(moved);
    QCOMPARE(field.count(), 1);
    QCOMPARE(modified.count(), 1);
    QCOMPARE(modified.first().first().toBool(), true);
    QCOMPARE(name.count(), 0); // the field's name did not change
    QCOMPARE(document.field().boundary[1], Vec2(90.0, 140.0));

    Machine machineEdit = document.machine();
    machineEdit.implementWidth = 3.6;
    document.setMachine(machineEdit);
    PlanSettings settingsEdit = document.settings();
    settingsEdit.startNode = 2;
    document.setSettings(settingsEdit);
    QCOMPARE(machine.count(), 1);
    QCOMPARE(settings.count(), 1);
    QCOMPARE(field.count(), 1); // only what changed is announced
    QCOMPARE(modified.count(), 1); // already modified: no second announcement
    QCOMPARE(document.machine().implementWidth, 3.6);
    QCOMPARE(document.settings().startNode, 2);

    document.setName(QStringLiteral("North field"));
    QCOMPARE(name.count(), 1);
    QCOMPARE(document.displayName(), QStringLiteral("North field"));
    document.setName(QStringLiteral("North field"));
    QCOMPARE(name.count(), 1);
}

void ProjectDocumentTest::displayName_data()
{
    QTest::addColumn<QString>("projectName");
    QTest::addColumn<QString>("fieldName");
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<QString>("expected");
    QTest::newRow("project name first") << "Spring tillage" << "North" << "/x/a.furrow" << "Spring tillage";
    QTest::newRow("then the field's") << "" << "North" << "/x/a.furrow" << "North";
    QTest::newRow("then the file's") << "" << "" << "/x/plot 7.field.csv" << "plot 7.field";
    QTest::newRow("else untitled") << "" << "" << "" << "Untitled";
    QTest::newRow("non-ASCII kept") << "Нива „Герена“" << "" << "" << "Нива „Герена“";
}

void ProjectDocumentTest::displayName()
{
    QFETCH(QString, projectName);
    QFETCH(QString, fieldName);
    QFETCH(QString, fileName);
    QFETCH(QString, expected);
    Project project = exampleProject();
    project.name = projectName.toStdString();
    project.field.name = fieldName.toStdString();
    ProjectDocument document;
    document.setProject(project, fileName);
    QCOMPARE(document.displayName(), expected);
}

void ProjectDocumentTest::savingClearsModified()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    document.setName(QStringLiteral("renamed"));
    QVERIFY(document.isModified());
    QSignalSpy modified(&document, &ProjectDocument::modifiedChanged);
    QSignalSpy fileName(&document, &ProjectDocument::fileNameChanged);
    document.setFileName(QStringLiteral("/tmp/renamed.furrow"));
    document.setModified(false);
    QCOMPARE(fileName.count(), 1);
    QCOMPARE(modified.count(), 1);
    QVERIFY(!document.isModified());
}

void ProjectDocumentTest::undoRedoEveryKindOfEdit()
{
    ProjectDocument document;
    const Project original = exampleProject();
    document.setProject(original, QString());
    QUndoStack *stack = document.undoStack();

    Field field = document.field();
    field.boundary[2] = Vec2(101.0, 99.0);
    document.editField(field, QStringLiteral("Move corner 3"));
    Machine machine = document.machine();
    machine.turningRadius = 2.5;
    document.editMachine(machine, QStringLiteral("Turning radius"));
    PlanSettings settings = document.settings();
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    document.editSettings(settings, QStringLiteral("Method"));
    document.editName(QStringLiteral("North"), QStringLiteral("Rename"));
    Machine preset = document.machine();
    preset.implementWidth = 2.0;
    preset.passSpacing = 2.0;
    PlanSettings presetSettings = document.settings();
    presetSettings.startNode = 3;
    document.editMachineAndSettings(preset, presetSettings, QStringLiteral("Preset"));
    QCOMPARE(stack->count(), 5);
    QCOMPARE(stack->text(0), QStringLiteral("Move corner 3"));
    QVERIFY(document.isModified());

    const Project edited = document.project();
    while (stack->canUndo())
        stack->undo();
    QVERIFY(document.project() == original);
    QVERIFY(!document.isModified());
    while (stack->canRedo())
        stack->redo();
    QVERIFY(document.project() == edited);
    QCOMPARE(document.machine().implementWidth, 2.0);
    QCOMPARE(document.settings().startNode, 3);
    QCOMPARE(document.displayName(), QStringLiteral("North"));

    // One step of machine and settings together, planned once.
    QSignalSpy started(&document, &ProjectDocument::planStarted);
    stack->undo();
    QCOMPARE(started.count(), 1);
    QCOMPARE(document.machine().implementWidth, original.machine.implementWidth);
    QCOMPARE(document.settings().startNode, 1);
    QCOMPARE(document.settings().method, Method::Return);
}

void ProjectDocumentTest::editsMergeWithinOneSession()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    const Vec2 start = document.field().boundary[1];
    // A drag: many moves of one corner, one step.
    for (int i = 1; i <= 10; ++i) {
        Field field = document.field();
        field.boundary[1] = start + Vec2(i, 0.5 * i);
        document.editField(field, QStringLiteral("Move corner 2"), QStringLiteral("field/vertex/1"));
    }
    document.endEditSession();
    QCOMPARE(document.undoStack()->count(), 1);
    QCOMPARE(document.field().boundary[1], Vec2(start + Vec2(10.0, 5.0)));
    // The next drag of the same corner is a step of its own.
    Field again = document.field();
    again.boundary[1] = start;
    document.editField(again, QStringLiteral("Move corner 2"), QStringLiteral("field/vertex/1"));
    QCOMPARE(document.undoStack()->count(), 2);
    // Another key does not merge either.
    Machine machine = document.machine();
    machine.turningRadius = 2.0;
    document.editMachine(machine, QStringLiteral("Turning radius"), QStringLiteral("machine/turning_radius_m"));
    machine.turningRadius = 2.2;
    document.editMachine(machine, QStringLiteral("Turning radius"), QStringLiteral("machine/turning_radius_m"));
    QCOMPARE(document.undoStack()->count(), 3);
    document.undoStack()->undo();
    QCOMPARE(document.machine().turningRadius, exampleProject().machine.turningRadius);
    document.undoStack()->undo();
    QCOMPARE(document.field().boundary[1], Vec2(start + Vec2(10.0, 5.0)));
    document.undoStack()->undo();
    QCOMPARE(document.field().boundary[1], start);
}

void ProjectDocumentTest::editThatChangesNothingIsNoStep()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QSignalSpy field(&document, &ProjectDocument::fieldChanged);
    document.editField(document.field(), QStringLiteral("Nothing"));
    document.editMachine(document.machine(), QStringLiteral("Nothing"), QStringLiteral("machine/x"));
    QCOMPARE(document.undoStack()->count(), 0);
    QCOMPARE(field.count(), 0);
    QVERIFY(!document.isModified());
    // A drag that comes back to where it began leaves no step.
    const Field original = document.field();
    Field moved = original;
    moved.boundary[0] += Vec2(3.0, 0.0);
    document.editField(moved, QStringLiteral("Move corner 1"), QStringLiteral("field/vertex/0"));
    document.editField(original, QStringLiteral("Move corner 1"), QStringLiteral("field/vertex/0"));
    QCOMPARE(document.undoStack()->count(), 0);
    QVERIFY(document.field() == original);
}

void ProjectDocumentTest::undoToSavedStateIsUnmodified()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QStringLiteral("/tmp/a.furrow"));
    Machine machine = document.machine();
    machine.forwardSpeed = 1.2;
    document.editMachine(machine, QStringLiteral("Speed"));
    document.markSaved();
    QVERIFY(!document.isModified());
    machine.forwardSpeed = 1.5;
    document.editMachine(machine, QStringLiteral("Speed"));
    QVERIFY(document.isModified());
    document.undoStack()->undo();
    QVERIFY(!document.isModified());
    document.undoStack()->undo();
    QVERIFY(document.isModified()); // before the save
}

void ProjectDocumentTest::openingClearsHistory()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    document.editName(QStringLiteral("x"), QStringLiteral("Rename"));
    QCOMPARE(document.undoStack()->count(), 1);
    document.setProject(exampleProject(), QStringLiteral("/tmp/b.furrow"));
    QCOMPARE(document.undoStack()->count(), 0);
    QVERIFY(!document.isModified());
}

QTEST_GUILESS_MAIN(ProjectDocumentTest)
#include "project_document_test.moc"
