acto_test_folder(physics)
