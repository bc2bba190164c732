// An instruction's operation, interned: equal names share one entry, so
// comparing two ops compares pointers, and the entry keeps what the
// optimizer and the interpreter ask of an op for every instruction, many
// times per pass (whether it is control flow, its builtin flags), so that
// they never look a name up more than once.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace sheen {

class Op {
public:
    Op();  // the empty name
    // Interns the name (thread-safe); implicit, so that `ins.op = "assign"` reads well.
    Op(std::string_view name);
    Op(const char* name) : Op(std::string_view(name)) {}
    Op(const std::string& name) : Op(std::string_view(name)) {}

    const std::string& name() const { return entry_->name; }
    // if, loop, break, continue, functioncall, return, illuminance,
    // illuminate, solar and gather: the instructions that change the run mask.
    bool control() const { return entry_->control; }
    // Writes only part of its result (an element, a component) and keeps the rest.
    bool partial_write() const { return entry_->partial_write; }
    // An operator or a builtin of the registry: the others are unknown to the optimizer.
    bool known() const { return entry_->known; }
    // The union of the builtin's BuiltinFlag over its signatures (0 for operators).
    uint32_t builtin_flags() const { return entry_->builtin_flags; }

    bool operator==(const Op& o) const { return entry_ == o.entry_; }
    // The first letters decide most comparisons, without measuring `s`.
    bool operator==(const char* s) const { return entry_->name[0] == s[0] && entry_->name == s; }
    bool operator==(const std::string& s) const { return entry_->name == s; }
    bool operator==(std::string_view s) const { return entry_->name == s; }

    // The copy instruction, which passes make and look for in every instruction.
    static const Op& assign();

    struct Entry {
        std::string name;
        bool control = false, partial_write = false, known = false;
        uint32_t builtin_flags = 0;
    };

private:
    const Entry* entry_;
};

}  // namespace sheen
