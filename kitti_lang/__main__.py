from kitti_lang.cli import main

main()
