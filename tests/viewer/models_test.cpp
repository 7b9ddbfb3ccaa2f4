// The core's plain models: log, operators, panels, sparse text.

#include <gtest/gtest.h>

#include "viewer/world/log_model.h"
#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"
#include "viewer/world/text_column.h"

namespace nb::viewer {
namespace {

TEST(LogModelTest, IsBoundedAndSequenced) {
    LogModel log(3);
    for (int i = 0; i < 5; ++i)
        log.append(LogLevel::Info, {}, "viewer", "line " + std::to_string(i));
    ASSERT_EQ(log.entries().size(), 3u);
    EXPECT_EQ(log.entries().front().text, "line 2");
    EXPECT_EQ(log.lastSequence(), 5u);
    EXPECT_EQ(log.after(4)->text, "line 4");
    EXPECT_EQ(log.after(5), log.entries().end());
}

TEST(OperatorRegistryTest, SessionsOwnTheirOperators) {
    OperatorRegistry ops;
    ops.add({{SessionId{1}, 1},
             OperatorMenu::Algorithm,
             "Hull",
             "Ctrl+H",
             OperatorKind::Algorithm,
             "",
             ""});
    ops.add(
        {{SessionId{2}, 1}, OperatorMenu::Scene, "Points", "", OperatorKind::Generator, "", ""});
    ops.setActive(OperatorKey{SessionId{1}, 1});
    ops.removeSession(SessionId{1});
    EXPECT_EQ(ops.operators().size(), 1u);
    EXPECT_FALSE(ops.active());
    EXPECT_NE(ops.find({SessionId{2}, 1}), nullptr);
}

PanelSpec samplePanel() {
    PanelSpec panel;
    panel.op = {SessionId{1}, 4};
    BoxLayoutSpec box;
    box.children.push_back(
        WidgetSpec{2, "points", "", false, SpinBoxSpec{false, 10, 0, 100, 1, 0, true}});
    box.children.push_back(WidgetSpec{3, "kind", "", false, ComboBoxSpec{{"box", "ball"}, 0}});
    box.children.push_back(WidgetSpec{4, "run", "", false, ButtonSpec{}});
    panel.root = WidgetSpec{1, "", "", false, std::move(box)};
    return panel;
}

TEST(PanelModelTest, UpdatesChangeTheStoredPanel) {
    PanelModel panels;
    panels.define(samplePanel());
    WidgetUpdate u;
    u.op = {SessionId{1}, 4};
    u.widget = 2;
    u.value = 55.0;
    u.maximum = 200.0;
    ASSERT_FALSE(panels.update(u));
    const auto& spin = std::get<SpinBoxSpec>(findWidget(panels.find(u.op)->root, 2)->kind);
    EXPECT_EQ(spin.value, 55.0);
    EXPECT_EQ(spin.maximum, 200.0);

    WidgetUpdate combo;
    combo.op = u.op;
    combo.widget = 3;
    combo.items = {"a", "b", "c"};
    combo.value = std::uint32_t(2);
    ASSERT_FALSE(panels.update(combo));
    EXPECT_EQ(std::get<ComboBoxSpec>(findWidget(panels.find(u.op)->root, 3)->kind).current, 2u);
}

TEST(PanelModelTest, AFilePathTakesATextUpdate) {
    PanelModel panels;
    PanelSpec panel = samplePanel();
    std::get<BoxLayoutSpec>(panel.root.kind)
        .children.push_back(
            WidgetSpec{5, "file", "", false, FilePathSpec{"", FileDialogMode::Save, {".obj"}}});
    panels.define(std::move(panel));
    WidgetUpdate u;
    u.op = {SessionId{1}, 4};
    u.widget = 5;
    u.value = std::string("/tmp/a.obj");
    ASSERT_FALSE(panels.update(u));
    const auto& file = std::get<FilePathSpec>(findWidget(panels.find(u.op)->root, 5)->kind);
    EXPECT_EQ(file.path, "/tmp/a.obj");
    EXPECT_EQ(file.mode, FileDialogMode::Save);
    u.value = 3.0;  // not a number field
    EXPECT_TRUE(panels.update(u));
}

TEST(PanelModelTest, BadUpdatesAreRejectedWithoutChanges) {
    PanelModel panels;
    panels.define(samplePanel());
    WidgetUpdate u;
    u.op = {SessionId{1}, 4};
    u.widget = 4;
    u.value = true;  // a button has no checked state
    CommandResult r = panels.update(u);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "value");
    u.widget = 3;
    u.value = std::uint32_t(5);
    r = panels.update(u);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "value.index");
    u.widget = 99;
    r = panels.update(u);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->code, ErrorCode::UnknownId);
    u.op.op = 5;
    r = panels.update(u);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->field, "op");
}

TEST(TextColumnTest, SparseAndCompacting) {
    TextColumn column;
    EXPECT_LE(column.memoryBytes(), sizeof(std::string));  // nothing on the heap
    for (Slot s = 0; s < 1000; ++s)
        column.set(s, "value " + std::to_string(s));
    for (int round = 0; round < 50; ++round) {
        for (Slot s = 0; s < 1000; ++s)
            column.set(s, "rewritten " + std::to_string(round));
    }
    EXPECT_EQ(column.get(10), "rewritten 49");
    EXPECT_EQ(column.count(), 1000u);
    EXPECT_LT(column.memoryBytes(), 1000u * 40);  // garbage was compacted away
    column.clear(10);
    EXPECT_FALSE(column.has(10));
    EXPECT_EQ(column.get(10), "");
    EXPECT_EQ(column.get(5000), "");
}

}  // namespace
}  // namespace nb::viewer
