// find_guide() for the manipulation abstraction with 8-word nodes: one translation
// unit per instantiation, so that they compile in parallel.
#include <ltlmp/product/guide_search.hpp>

namespace ltlmp::product {
template Guide<typename Product<abstraction::BasicManipulation<abstraction::NodeWords<8>>>::state_type> find_guide(
    const Product<abstraction::BasicManipulation<abstraction::NodeWords<8>>>&, const GuideOptions&);
}  // namespace ltlmp::product
