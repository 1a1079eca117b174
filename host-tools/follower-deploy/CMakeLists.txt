# tandem deploy-follower: the follower program onto its ARM board over OpenSSH.
add_library(tandem_follower_deploy STATIC src/follower_deploy.cpp)
target_include_directories(tandem_follower_deploy PUBLIC include)
target_link_libraries(tandem_follower_deploy PUBLIC tandem_deploy)
tandem_hosted(tandem_follower_deploy)
