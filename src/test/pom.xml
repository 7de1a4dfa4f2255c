<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.teddyx</groupId>
    <artifactId>teddyx-parent</artifactId>
    <version>0.1.0</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>

  <!-- End-to-end tests that span modules, and the shared fixtures (sample strokes). -->
  <artifactId>teddyx-e2e</artifactId>
  <name>TeddyX end-to-end tests</name>
  <packaging>jar</packaging>

  <properties>
    <maven.install.skip>true</maven.install.skip>
    <maven.jar.skip>true</maven.jar.skip>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.teddyx</groupId>
      <artifactId>teddyx-app</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.teddyx</groupId>
      <artifactId>falcon-jni</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testSourceDirectory>java</testSourceDirectory>
    <testResources>
      <testResource>
        <directory>resources</directory>
      </testResource>
    </testResources>
    <directory>${project.basedir}/../../target/e2e</directory>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <teddyx.falconJniJar>${project.basedir}/../../falcon-jni/target/falcon-jni-${project.version}.jar</teddyx.falconJniJar>
            <teddyx.appJar>${project.basedir}/../../teddyx-app/target/teddyx-app-${project.version}.jar</teddyx.appJar>
            <teddyx.root>${project.basedir}/../..</teddyx.root>
            <teddyx.falconEmulator>${project.basedir}/../../falcon-jni/target/native-build/test/falcon-emulator-run</teddyx.falconEmulator>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
