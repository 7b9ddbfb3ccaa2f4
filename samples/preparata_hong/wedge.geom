nubuck-geom 1
# O'Rourke's wedge: the left polyhedron of the wedge-and-box pair. Its ridge
# 2-5 pokes out above the box, so both faces beside it are hidden and the
# band of the merge crosses the ridge twice. Sheared to general position.
vertices 6 exact
0.0 -0.5 0.0 0 -1/2 0
0.0 0.5 0.0 0 1/2 0
0.0 0.0 3.0 0 0 3
1.0 -0.4 0.14285714285714285 1 -2/5 1/7
1.0 0.6 0.14285714285714285 1 3/5 1/7
1.0 0.1 3.142857142857143 1 1/10 22/7
edges 0
faces 5
3 2 1 0
3 4 5 3
4 1 4 3 0
4 2 5 4 1
4 0 3 5 2
end
