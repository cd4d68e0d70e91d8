NAME : UnknownEdgeWeightType
COMMENT : ATT (pseudo-Euclidean) distances are not supported
TYPE : TSP
DIMENSION : 3
EDGE_WEIGHT_TYPE : ATT
NODE_COORD_SECTION
1 0 0
2 10 0
3 0 10
EOF
