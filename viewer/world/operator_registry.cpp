#include "viewer/world/operator_registry.h"

namespace nb::viewer {

void OperatorRegistry::add(OperatorSpec spec) {
    const OperatorKey key = spec.key;
    _operators[key] = std::move(spec);
}

bool OperatorRegistry::remove(OperatorKey key) {
    if (_active == key) {
        _active.reset();
    }
    if (_running == key) {
        _running.reset();
    }
    return _operators.erase(key) > 0;
}

void OperatorRegistry::removeSession(SessionId session) {
    if (_active && _active->session == session) {
        _active.reset();
    }
    if (_running && _running->session == session) {
        _running.reset();
    }
    for (auto it = _operators.begin(); it != _operators.end();) {
        it = it->first.session == session ? _operators.erase(it) : std::next(it);
    }
}

const OperatorSpec* OperatorRegistry::find(OperatorKey key) const {
    auto it = _operators.find(key);
    return it == _operators.end() ? nullptr : &it->second;
}

}  // namespace nb::viewer
