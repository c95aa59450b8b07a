vtketf_add_python_tests()
