from tonguepipe.cli import main

main()
