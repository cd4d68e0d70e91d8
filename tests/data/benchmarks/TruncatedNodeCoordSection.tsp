NAME : TruncatedNodeCoordSection
COMMENT : DIMENSION says 5 nodes, the section stops after 3
TYPE : TSP
DIMENSION : 5
EDGE_WEIGHT_TYPE : EUC_2D
NODE_COORD_SECTION
1 0 0
2 10 0
3 0 10
EOF
