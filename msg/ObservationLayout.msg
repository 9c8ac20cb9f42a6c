# The unified observation vector's components (docs/method.md §7), latched by composer_node: component i
# occupies [offset[i], offset[i] + size[i]).
string[] names
uint32[] offsets
uint32[] sizes
uint32 total_size
