mpct_add_test(test_expr expr/ExpressionParserTest.cpp expr/TapeTest.cpp)
mpct_add_test(test_problem problem/ProblemReaderTest.cpp)
mpct_add_test(test_model model/ModelTest.cpp)
