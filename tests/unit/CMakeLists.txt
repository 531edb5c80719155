acto_test_folder(unit)
