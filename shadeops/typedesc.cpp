#include "typedesc.h"

namespace sheen {

const char* base_type_name(BaseType b) {
    switch (b) {
    case BaseType::Void: return "void";
    case BaseType::Float: return "float";
    case BaseType::String: return "string";
    case BaseType::Color: return "color";
    case BaseType::Point: return "point";
    case BaseType::Vector: return "vector";
    case BaseType::Normal: return "normal";
    case BaseType::Matrix: return "matrix";
    }
    return "?";
}

std::optional<BaseType> base_type_from_name(std::string_view n) {
    static constexpr BaseType all[] = {BaseType::Void,  BaseType::Float,  BaseType::String, BaseType::Color,
                                       BaseType::Point, BaseType::Vector, BaseType::Normal, BaseType::Matrix};
    for (BaseType b : all)
        if (n == base_type_name(b)) return b;
    return std::nullopt;
}

const char* storage_name(Storage s) { return s == Storage::Uniform ? "uniform" : "varying"; }

std::string TypeDesc::name() const {
    std::string s = base_type_name(base);
    if (arraylen > 0) s += "[" + std::to_string(arraylen) + "]";
    else if (arraylen < 0) s += "[]";
    return s;
}

}  // namespace sheen
