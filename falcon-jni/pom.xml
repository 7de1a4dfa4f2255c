<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.teddyx</groupId>
    <artifactId>teddyx-parent</artifactId>
    <version>0.1.0</version>
  </parent>

  <artifactId>falcon-jni</artifactId>
  <name>TeddyX falcon-jni</name>
  <description>The Novint HDAL API over JNI, with the native library packed inside the jar.</description>

  <properties>
    <native.source.dir>${project.basedir}/../native</native.source.dir>
    <native.build.dir>${project.build.directory}/native-build</native.build.dir>
    <native.header.dir>${project.build.directory}/native-headers</native.header.dir>
    <!-- Where the library sits inside the jar: natives/<os>/<arch>/, as LWJGL lays it out. -->
    <native.jar.dir>${project.build.outputDirectory}/natives/linux/x86_64</native.jar.dir>
    <native.build.type>Release</native.build.type>
    <native.sanitize>OFF</native.sanitize>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <compilerArgs combine.children="append">
            <!-- JNI headers come from javac, never written by hand. -->
            <arg>-h</arg>
            <arg>${native.header.dir}</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <executions>
          <execution>
            <id>native-configure</id>
            <phase>process-classes</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>cmake</executable>
              <arguments>
                <argument>-S</argument><argument>${native.source.dir}</argument>
                <argument>-B</argument><argument>${native.build.dir}</argument>
                <argument>-DCMAKE_BUILD_TYPE=${native.build.type}</argument>
                <argument>-DTEDDYX_VERSION=${project.version}</argument>
                <argument>-DTEDDYX_JNI_HEADER_DIR=${native.header.dir}</argument>
                <argument>-DTEDDYX_JAVA_HOME=${java.home}</argument>
                <argument>-DTEDDYX_OUTPUT_DIR=${native.jar.dir}</argument>
                <argument>-DTEDDYX_SANITIZE=${native.sanitize}</argument>
              </arguments>
            </configuration>
          </execution>
          <execution>
            <id>native-build</id>
            <phase>process-classes</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <executable>cmake</executable>
              <arguments>
                <argument>--build</argument><argument>${native.build.dir}</argument>
                <argument>--parallel</argument><argument>2</argument>
              </arguments>
            </configuration>
          </execution>
          <execution>
            <id>native-test</id>
            <phase>test</phase>
            <goals><goal>exec</goal></goals>
            <configuration>
              <skip>${skipTests}</skip>
              <executable>ctest</executable>
              <workingDirectory>${native.build.dir}</workingDirectory>
              <arguments>
                <argument>--output-on-failure</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <argLine>-Xcheck:jni</argLine>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
