#include "nb/ops/operator_host.h"

#include <exception>

#include "builtin_operator.h"
#include "edit_operators.h"
#include "file_operators.h"
#include "generator_operators.h"
#include "mesh_operators.h"
#include "own_mesh_editor.h"

namespace nb::ops {

OperatorHost::OperatorHost(Session& session)
    : _session(session),
      _context(std::make_unique<OperatorContext>(session)),
      _meshEditor(std::make_unique<OwnMeshEditor>()) {
    _session.onOperatorInvoked(
        [this](const OperatorInvokedEvent& e) { dispatch([this, e] { invoked(e.op); }); });
    _session.onOperatorFinishRequest([this](const OperatorFinishRequestEvent& e) {
        dispatch([this, e] { finishRequested(e.op); });
    });
    _session.onWidget([this](const WidgetEvent& e) { dispatch([this, e] { widget(e); }); });
    _session.onSelectionChanged([this](const SelectionChangedEvent& e) {
        dispatch([this, e] { selection(e.selection); });
    });
    _session.onVertexEdited([this](const VertexEditedEvent& e) {
        dispatch([this, e] { _meshEditor->vertexEdited(*_context, e); });
    });
}

void OperatorHost::dispatch(std::function<void()> handler) {
    // Queries made inside an operator deliver events meanwhile; running those handlers
    // nested would let a second operator start in the middle of the first. Queue them
    // and run them in order once the current one returns.
    _pending.push_back(std::move(handler));
    if (_dispatching) {
        return;
    }
    _dispatching = true;
    while (!_pending.empty()) {
        auto next = std::move(_pending.front());
        _pending.pop_front();
        next();
    }
    _dispatching = false;
}

OperatorHost::~OperatorHost() = default;

void OperatorHost::addBuiltinOperators(const std::filesystem::path& meshFolder) {
    add(std::make_unique<RandomPointsOperator>());
    add(std::make_unique<PlatonicSolidOperator>());
    add(std::make_unique<ConvexHullOperator>());
    add(std::make_unique<DelaunayOperator>());
    add(std::make_unique<VoronoiOperator>());
    add(std::make_unique<LoadMeshOperator>(meshFolder));
    add(std::make_unique<SaveMeshOperator>(meshFolder));
    add(std::make_unique<DeleteOperator>());
    add(std::make_unique<JoinOperator>());
    add(std::make_unique<TransformOperator>());
    add(std::make_unique<MergeVerticesOperator>());
    add(std::make_unique<Delaunay3Operator>());
}

OperatorId OperatorHost::add(std::unique_ptr<BuiltinOperator> op) {
    const OperatorId id = _session.registerOperator(op->spec());
    op->setId(id);
    const Panel panel = op->panel();
    if (auto valid = panel.validate(); !valid) {
        // A bug in a built-in panel: say so loudly rather than run without a panel.
        _session.log(op->spec().label + ": invalid panel: " + valid.error().describe(),
                     LogLevel::Error);
    }
    _session.definePanel(id, panel);
    _operators.push_back(std::move(op));
    return id;
}

BuiltinOperator* OperatorHost::find(OperatorId op) {
    for (auto& o : _operators) {
        if (o->id() == op) {
            return o.get();
        }
    }
    return nullptr;
}

void OperatorHost::invoked(OperatorId op) {
    BuiltinOperator* next = find(op);
    if (next == nullptr) {
        return;  // another client's operator
    }
    const std::string label = next->spec().label;
    InvokeOutcome outcome;
    try {
        outcome = next->invoke(*_context);
    } catch (const std::exception& e) {
        outcome = InvokeOutcome::declined(std::string("internal error: ") + e.what());
    }
    if (outcome.kind == InvokeOutcome::Kind::Declined) {
        _context->warning(label + ": " + outcome.reason);
        _session.declineOperator(op, outcome.reason);
        return;
    }
    if (_active && *_active != op) {
        if (BuiltinOperator* previous = find(*_active)) {
            try {
                previous->finish(*_context);
            } catch (const std::exception& e) {
                _context->error(previous->spec().label + " failed to finish: " + e.what());
            }
        }
    }
    _active = op;
    if (outcome.kind == InvokeOutcome::Kind::Done) {
        _session.finishOperator(op);
    }
}

void OperatorHost::finishRequested(OperatorId op) {
    BuiltinOperator* o = find(op);
    if (o == nullptr) {
        return;
    }
    if (_active == op) {
        try {
            o->finish(*_context);
        } catch (const std::exception& e) {
            _context->error(o->spec().label + " failed to finish: " + e.what());
        }
        _active.reset();
    }
    _session.finishOperator(op);
}

void OperatorHost::operatorFinished(OperatorId op) {
    if (_active == op) {
        _active.reset();
    }
    _session.finishOperator(op);
}

void OperatorHost::widget(const WidgetEvent& event) {
    BuiltinOperator* o = find(event.op);
    if (o == nullptr || _active != event.op) {
        return;  // only the active operator's panel is live
    }
    try {
        o->widgetChanged(*_context, event);
    } catch (const std::exception& e) {
        _context->error(o->spec().label + " failed: " + e.what());
    }
}

void OperatorHost::selection(const Selection& selection) {
    if (!_active) {
        return;
    }
    BuiltinOperator* o = find(*_active);
    if (o == nullptr) {
        return;
    }
    try {
        o->selectionChanged(*_context, selection);
    } catch (const std::exception& e) {
        _context->error(o->spec().label + " failed: " + e.what());
    }
}

int OperatorHost::run(const std::atomic<bool>& stop,
                      std::optional<std::chrono::milliseconds> exitAfterViewerLoss) {
    using Clock = std::chrono::steady_clock;
    std::optional<Clock::time_point> lostSince;
    while (!stop.load()) {
        const auto state = _session.state();
        if (state == ConnectionState::Refused) {
            return 1;
        }
        if (state == ConnectionState::Closed) {
            return 0;
        }
        if (state == ConnectionState::Connected) {
            lostSince.reset();
        } else if (exitAfterViewerLoss && _session.stats().connects > 0) {
            // Counted by handshakes, not by sampling the state: a connection shorter than
            // one loop turn still counts.
            if (!lostSince) {
                lostSince = Clock::now();
            } else if (Clock::now() - *lostSince > *exitAfterViewerLoss) {
                return 0;
            }
        }
        _session.processEvents(std::chrono::milliseconds(100));
    }
    return 0;
}

}  // namespace nb::ops
