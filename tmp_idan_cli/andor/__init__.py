"""AND/OR graphs: the graph, its augmented form, the graph network and static solving."""
