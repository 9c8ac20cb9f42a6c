# The unified observation vector's components (docs/method.md §7), latched by composer_node: component i
# occupies [offset[i], offset[i] + size[i]).
string[] names
uint32[] offsets
uint32[] sizes
uint32 total_size
# Per component, the entries behind its values (for ':own' selection): element_counts[i] names of
# `elements`, in component order (the joint of each entry of a joint component, the parent joint
# of each link of a link component, "" for the root, "object" for the object); 0 for the others.
uint32[] element_counts
string[] elements
