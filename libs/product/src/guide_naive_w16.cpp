// find_guide() for the naive abstraction with 16-word nodes: one translation
// unit per instantiation, so that they compile in parallel.
#include <ltlmp/product/guide_search.hpp>

namespace ltlmp::product {
template Guide<typename Product<abstraction::BasicNaive<abstraction::NodeWords<16>>>::state_type> find_guide(
    const Product<abstraction::BasicNaive<abstraction::NodeWords<16>>>&, const GuideOptions&);
}  // namespace ltlmp::product
