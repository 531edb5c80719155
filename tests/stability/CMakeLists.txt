acto_test_folder(stability)
